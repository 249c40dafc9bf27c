#include "tasks/run/slurm_array.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string_view>

#include "engine/util/atomic_file.h"
#include "engine/util/binary_io.h"
#include "engine/util/text_quoting.h"
#include "tasks/run/run_folder.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// whether s is non-empty and every character of it is a letter, a digit or one of `others`
bool made_of(const std::string& s, std::string_view others) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [&](unsigned char c) {
    return std::isalnum(c) || others.find(static_cast<char>(c)) != std::string_view::npos;
  });
}

// [D-]HH:MM:SS, hours of 1 to 4 digits, minutes and seconds below 60
bool is_time_limit(const std::string& t) {
  const std::size_t dash = t.find('-');
  const std::string days = dash == std::string::npos ? "" : t.substr(0, dash);
  const std::string clock = dash == std::string::npos ? t : t.substr(dash + 1);
  auto digits = [](const std::string& d) {
    return !d.empty() &&
           std::all_of(d.begin(), d.end(), [](unsigned char c) { return std::isdigit(c); });
  };
  if (dash != std::string::npos && !digits(days)) return false;
  const std::size_t a = clock.find(':'), b = a == std::string::npos ? a : clock.find(':', a + 1);
  if (b == std::string::npos || clock.find(':', b + 1) != std::string::npos) return false;
  const std::string h = clock.substr(0, a), m = clock.substr(a + 1, b - a - 1),
                    sec = clock.substr(b + 1);
  return digits(h) && h.size() <= 4 && digits(m) && m.size() == 2 && m[0] <= '5' && digits(sec) &&
         sec.size() == 2 && sec[0] <= '5';
}

// s as one word of a bash command line
std::string quoted(const std::string& s) {
  if (made_of(s, "_./:=,+@%-")) return s;
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string quoted(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) {
    if (!out.empty()) out += ' ';
    out += quoted(w);
  }
  return out;
}

// #SBATCH lines are split on white space, and the tasks file on tabs
void check_path_for_slurm(const std::string& path) {
  if (path.find_first_of(" \t\n\r") != std::string::npos) {
    throw std::invalid_argument("'" + path +
                                "' holds white space, which Slurm's #SBATCH lines cannot take: "
                                "run from, and write to, folders without");
  }
}

// the run folder a job writes: the argument after --out (a new run) or --resume
std::string run_dir_of(const SweepJob& job) {
  for (std::size_t i = 0; i + 1 < job.args.size(); ++i) {
    if (job.args[i] == "--out" || job.args[i] == "--resume") return job.args[i + 1];
  }
  throw std::logic_error("a sweep job without --out or --resume");
}

fs::path absolute_folder(const SweepPlan& plan) {
  return fs::absolute(plan.folder).lexically_normal();
}

// the runs side by side in one array task: never more than there are runs
int runs_per_task(const SweepPlan& plan, const SlurmOptions& o) {
  return std::max(1, std::min<int>(o.runs_per_node, static_cast<int>(plan.jobs.size())));
}

// the lines every script starts with: the job's name, resources and working folder
void write_header(std::ostringstream& s, const SlurmOptions& o, const std::string& name,
                  const std::string& workdir) {
  s << "#!/bin/bash\n";
  s << "#SBATCH --job-name=" << name << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.time.empty()) s << "#SBATCH --time=" << o.time << "\n";
  s << "#SBATCH --chdir=" << workdir << "\n";
}

std::string job_name(const SweepPlan& plan) {
  std::string name = absolute_folder(plan).filename().string();
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  }
  return "ruda-" + name;
}

}  // namespace

void check_folders_for_slurm(const std::string& out) {
  check_path_for_slurm(fs::current_path().string());
  check_path_for_slurm(fs::absolute(out).lexically_normal().string());
}

void check_slurm_options(const SlurmOptions& o) {
  if (o.cpus_per_run < 1) throw std::invalid_argument("--cpus-per-run must be at least 1");
  if (o.runs_per_node < 1) throw std::invalid_argument("--runs-per-node must be at least 1");
  if (o.mpi_ranks < 1) throw std::invalid_argument("--mpi-ranks must be at least 1");
  if (!o.time.empty() && !is_time_limit(o.time)) {
    throw std::invalid_argument("--time must be HH:MM:SS or D-HH:MM:SS (e.g. 12:00:00), not '" +
                                o.time + "'");
  }
  if (!o.partition.empty() && !made_of(o.partition, "_.,-")) {
    throw std::invalid_argument("--partition '" + o.partition +
                                "' is not a Slurm partition name (letters, digits, _ . - ,)");
  }
}

std::string slurm_task_line(const SweepJob& job) {
  std::string line = run_dir_of(job) + "\t" + job.log;
  for (const auto& a : job.args) {
    if (a.empty() || a.find_first_of("\t\n\r") != std::string::npos) {
      throw std::invalid_argument("the argument '" + a +
                                  "' cannot go into a Slurm tasks file (empty, or a tab or "
                                  "line break in it)");
    }
    line += "\t" + a;
  }
  return line + "\n";
}

std::string slurm_array_script(const SweepPlan& plan, const SlurmOptions& o,
                               const std::string& tasks_file, const std::string& workdir) {
  const int per_task = runs_per_task(plan, o);
  const int n = static_cast<int>(plan.jobs.size());
  const int array_tasks = (n + per_task - 1) / per_task;
  const bool mpi = o.mpi_ranks > 1;
  std::ostringstream s;
  write_header(s, o, job_name(plan), workdir);
  s << "#SBATCH --array=0-" << array_tasks - 1 << "\n";
  // with MPI, a task per rank and srun places them; without, one task holding every run's CPUs
  s << "#SBATCH --ntasks=" << (mpi ? per_task * o.mpi_ranks : 1) << "\n";
  s << "#SBATCH --cpus-per-task=" << (mpi ? o.cpus_per_run : per_task * o.cpus_per_run) << "\n";
  // Slurm expands % in the file name: the folder's own %s doubled
  s << "#SBATCH --output=" << sbatch_filename((absolute_folder(plan) / "logs").string())
    << "/slurm-%A_%a.out\n";
  s << "#SBATCH --requeue\n";
  s << "#SBATCH --signal=B:TERM@60\n";
  s << "# written by ruda (tasks/run/slurm_array.h): " << n << " runs, " << per_task
    << " per array task, " << o.cpus_per_run << " threads each"
    << (mpi ? " on each of " + std::to_string(o.mpi_ranks) + " MPI ranks" : std::string()) << "\n";
  s << "set -u\n";
  s << "tasks=" << quoted(tasks_file) << "\n";
  s << "per_task=" << per_task << "\n";
  s << "threads=" << o.cpus_per_run << "\n";
  if (mpi) {
    // pmix: ruda's MPI needs it (docs/clusters.md "Many machines"); a rank that dies ends the run
    s << "launch=(srun --mpi=pmix --kill-on-bad-exit=1 --exact -n " << o.mpi_ranks << " -c "
      << o.cpus_per_run << ")\n";
  } else {
    s << "launch=()\n";
  }
  s << R"(
# one run: its folder, its log, its command. A requeued task finds its run finished (nothing
# to do), checkpointed (resumed) or started without a checkpoint (started again), as a sweep
# planned again would
start_run() {
  local dir=$1 log=$2
  shift 2
  if [ -e "$dir/)"
    << RunFolder::kSummary << R"(" ]; then
    echo "$dir: finished already"
    exit 0
  elif [ -e "$dir/)"
    << RunFolder::kCheckpoint << R"(" ]; then
    set -- "$1" run --resume "$dir" --threads "$threads"
  elif [ -e "$dir/)"
    << RunFolder::kConfig << R"(" ]; then
    rm -rf "$dir"  # started, no checkpoint: ruda's own files only
  fi  # anything else ruda run takes if empty (or a killed start's temporaries), or refuses
  echo "$dir: $*"
  exec "${launch[@]}" "$@" >> "$log" 2>&1
}

first=$((SLURM_ARRAY_TASK_ID * per_task + 1))
mapfile -t lines < <(sed -n "${first},$((first + per_task - 1))p" "$tasks")
if [ ${#lines[@]} -eq 0 ]; then
  echo "no line $first in $tasks" >&2
  exit 1
fi
if [ ${#lines[@]} -eq 1 ]; then
  IFS=$'\t' read -r -a run <<< "${lines[0]}"
  start_run "${run[@]}"  # exec: the time limit's SIGTERM reaches ruda itself
fi
# several runs side by side: SIGTERM passed on to each, the task failing if one did
pids=()
trap 'kill -TERM "${pids[@]}" 2> /dev/null' TERM
for line in "${lines[@]}"; do
  IFS=$'\t' read -r -a run <<< "$line"
  start_run "${run[@]}" &
  pids+=($!)
done
status=0
for pid in "${pids[@]}"; do
  wait "$pid"
  code=$?
  while [ $code -gt 128 ] && kill -0 "$pid" 2> /dev/null; do  # a signal ended the wait
    wait "$pid"
    code=$?
  done
  [ $code -eq 0 ] || status=$code
done
exit $status
)";
  return s.str();
}

std::string slurm_analysis_script(const SweepPlan& plan, const SlurmOptions& o,
                                  const SlurmAnalysis& analysis, const std::string& workdir) {
  std::ostringstream s;
  write_header(s, o, job_name(plan) + "-analysis", workdir);
  s << "#SBATCH --ntasks=1\n";
  s << "#SBATCH --cpus-per-task=1\n";
  s << "#SBATCH --output=" << sbatch_filename((absolute_folder(plan) / "logs").string())
    << "/slurm-analysis-%j.out\n";
  s << "# written by ruda (tasks/run/slurm_array.h): the sweep's analysis once its array has "
       "ended\n";
  s << "set -u\n";
  if (!analysis.complete.empty()) {
    s << "runs=(";
    for (const auto& d : plan.run_dirs) s << "\n  " << quoted(d);
    s << ")\n";
    s << "missing=0\n";
    s << "for dir in \"${runs[@]}\"; do [ -e \"$dir/" << RunFolder::kSummary
      << "\" ] || missing=$((missing + 1)); done\n";
    s << "if [ $missing -eq 0 ]; then\n  exec " << quoted(analysis.complete) << "\nfi\n";
    s << "echo \"$missing of ${#runs[@]} runs have not finished: the analysis only\"\n";
  }
  s << "exec " << quoted(analysis.analyze) << "\n";
  return s.str();
}

SlurmScripts write_slurm_scripts(const SweepPlan& plan, const SlurmOptions& o,
                                 const SlurmAnalysis& analysis) {
  check_slurm_options(o);
  const std::string workdir = fs::current_path().string();
  check_path_for_slurm(workdir);
  check_path_for_slurm(absolute_folder(plan).string());
  std::string tasks;
  for (const auto& job : plan.jobs) tasks += slurm_task_line(job);
  const fs::path slurm = absolute_folder(plan) / "slurm";
  fs::create_directories(slurm);
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx",
                static_cast<unsigned long long>(fnv1a(tasks.data(), tasks.size())));
  SlurmScripts out;
  out.runs = static_cast<int>(plan.jobs.size());
  out.tasks_file = (slurm / ("tasks-" + std::string(hash) + ".tsv")).string();
  out.analysis_script = (slurm / "analysis.sbatch").string();
  if (!plan.jobs.empty()) {
    const int per_task = runs_per_task(plan, o);
    out.array_tasks = (out.runs + per_task - 1) / per_task;
    out.cpus_per_task = o.mpi_ranks > 1 ? o.cpus_per_run : per_task * o.cpus_per_run;
    out.array_script = (slurm / "array.sbatch").string();
    write_file_atomically(out.tasks_file, tasks);
    write_file_atomically(out.array_script, slurm_array_script(plan, o, out.tasks_file, workdir));
  }
  write_file_atomically(out.analysis_script, slurm_analysis_script(plan, o, analysis, workdir));
  return out;
}

}  // namespace ruda
