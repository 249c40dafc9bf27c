#include "tools/sweep_launch.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "engine/mpi/mpi_session.h"
#include "engine/util/atomic_file.h"
#include "engine/util/child_process.h"
#include "engine/util/file_read.h"
#include "engine/util/output_folder.h"
#include "engine/util/progress.h"
#include "engine/util/text_quoting.h"
#include "tools/commands.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// `ruda run ARGS...` in this process, its output into log: under MPI, where a child process
// could not join the job, the runs go one at a time through rank 0, each over every worker.
// returns the run's exit code; an MPI failure is thrown on, since it ends the job
int run_in_process(const std::vector<std::string>& args, const std::string& log) {
  CLI::App app;
  CommandAction action = add_run_command(app);
  std::vector<std::string> reversed(args.rbegin(), args.rend() - 1);  // CLI11 parses from the back
  app.parse(reversed);
  std::fflush(stdout);
  std::fflush(stderr);
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + log);
  const int saved_out = dup(STDOUT_FILENO), saved_err = dup(STDERR_FILENO);
  dup2(fd, STDOUT_FILENO);
  dup2(fd, STDERR_FILENO);
  close(fd);
  auto restore = [&] {
    std::fflush(stdout);
    std::fflush(stderr);
    dup2(saved_out, STDOUT_FILENO);
    dup2(saved_err, STDERR_FILENO);
    close(saved_out);
    close(saved_err);
  };
  int code = 1;
  try {
    code = action();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ruda: error: %s\n", e.what());
    if (mpi_work_outstanding()) {
      restore();
      throw;
    }
  }
  restore();
  return code;
}

// where a --submit records its job ids, for the next one to check
fs::path submitted_file(const fs::path& folder) { return folder / "slurm" / "submitted.txt"; }

// a later submission re-plans the grid, removing runs without a checkpoint: never while the jobs
// of the earlier one may still be writing them
void refuse_while_jobs_remain(const fs::path& folder) {
  const fs::path file = submitted_file(folder);
  const std::string squeue = find_on_path("squeue");
  if (!fs::exists(file) || squeue.empty()) return;
  std::istringstream lines(read_file(file.string(), "job ids", kMaxTextFileBytes));
  std::string role, id, ids;
  while (lines >> role >> id) {
    if (!ids.empty()) ids += ',';
    ids += id;
  }
  if (ids.empty()) return;
  // jobs long gone are unknown to squeue, which then fails: none remain
  const ChildOutput queued = run_capturing({squeue, "-h", "-o", "%i %T", "-j", ids});
  std::string remaining;
  std::istringstream out(queued.out);
  for (std::string line; std::getline(out, line);) {
    if (line.empty()) continue;
    if (!remaining.empty()) remaining += ", ";
    remaining += line;
  }
  if (queued.status == 0 && !remaining.empty()) {
    throw std::runtime_error("jobs of this sweep's last submission are still queued or running (" +
                             remaining + "): wait for them to end, or scancel " + ids +
                             ", then submit again");
  }
}

// sbatch --parsable ARGS...: the job id it prints
std::string sbatch(const std::string& program, std::vector<std::string> args) {
  args.insert(args.begin(), {program, "--parsable"});
  const ChildOutput r = run_capturing(args, ChildStream::kInherit);
  if (r.status != 0) {
    throw std::runtime_error("sbatch failed (exit " + std::to_string(r.status) + ") on " +
                             args.back() + ": see its message above");
  }
  // "ID" or "ID;CLUSTER"
  std::string id = r.out.substr(0, r.out.find_first_of(";\n"));
  if (id.empty() ||
      !std::all_of(id.begin(), id.end(), [](unsigned char c) { return std::isdigit(c); })) {
    throw std::runtime_error("sbatch printed '" + r.out + "', not a job id");
  }
  return id;
}

}  // namespace

void add_slurm_options(CLI::App* sub, SlurmRequest& r) {
  CLI::Option* slurm = sub->add_flag(
      "--slurm", r.slurm,
      "write a Slurm job array (SWEEP/slurm/array.sbatch, one array task per run) and the "
      "analysis job after it, instead of running here");
  sub->add_flag("--submit", r.submit, "submit both with sbatch and print the job ids")
      ->needs(slurm);
  sub->add_option("--partition", r.options.partition, "Slurm partition (default the cluster's)")
      ->needs(slurm);
  sub->add_option("--time", r.options.time,
                  "time limit of each array task, HH:MM:SS or D-HH:MM:SS (a run stopped by it "
                  "is resumed when the sweep is submitted again)")
      ->needs(slurm);
  sub->add_option("--cpus-per-run", r.options.cpus_per_run, "threads of each run")
      ->capture_default_str()
      ->needs(slurm);
  sub->add_option("--runs-per-node", r.options.runs_per_node,
                  "runs side by side in one array task (its CPUs: runs x cpus-per-run)")
      ->capture_default_str()
      ->needs(slurm);
  sub->add_option("--mpi-ranks", r.options.mpi_ranks,
                  "MPI ranks of each run (srun -n R ruda run ...); 1: no MPI")
      ->capture_default_str()
      ->needs(slurm);
}

int submit_sweep_to_slurm(SweepOptions o, const SlurmRequest& r,
                          const std::function<SlurmAnalysis(const SweepPlan&)>& analysis) {
  check_slurm_options(r.options);
  const std::string program = r.submit ? find_on_path("sbatch") : "";
  if (r.submit && program.empty()) {
    throw std::runtime_error(
        "sbatch not found on PATH: --submit needs Slurm's commands (run it where sbatch is, or "
        "leave --submit out to only write the scripts)");
  }
  const fs::path folder = o.out.empty() ? fs::path("results/sweep") : fs::path(o.out);
  check_folders_for_slurm(folder.string());  // before plan_sweep creates anything
  if (r.submit) refuse_while_jobs_remain(folder);
  o.threads = r.options.cpus_per_run;
  const SweepPlan plan = plan_sweep(o, self_executable());
  const SlurmScripts s = write_slurm_scripts(plan, r.options, analysis(plan));
  std::printf("slurm: %zu runs, %d to do", plan.run_dirs.size(), s.runs);
  if (s.runs > 0) {
    std::printf(" in %d array task(s) of %d CPU(s)\ntasks:    %s\narray:    %s\n", s.array_tasks,
                s.cpus_per_task, s.tasks_file.c_str(), s.array_script.c_str());
  } else {
    std::printf(": every run has finished\n");
  }
  std::printf("analysis: %s\n", s.analysis_script.c_str());
  if (!r.submit) {
    if (s.runs > 0) {
      std::printf(
          "submit with:\n  jobid=$(sbatch --parsable %s) &&\n  sbatch "
          "--dependency=afterany:$jobid %s\n",
          shell_quoted(s.array_script).c_str(), shell_quoted(s.analysis_script).c_str());
    } else {
      std::printf("submit with:\n  sbatch %s\n", shell_quoted(s.analysis_script).c_str());
    }
    return 0;
  }
  std::string record;
  if (s.runs > 0) {
    const std::string array = sbatch(program, {s.array_script});
    record += "array " + array + "\n";
    // recorded at once: the analysis failing to submit must not hide the array from a resubmit
    write_file_atomically(submitted_file(folder).string(), record);
    const std::string after =
        sbatch(program, {"--dependency=afterany:" + array, s.analysis_script});
    record += "analysis " + after + "\n";
    std::printf("submitted: array job %s (%d tasks), analysis job %s after it\n", array.c_str(),
                s.array_tasks, after.c_str());
  } else {
    const std::string after = sbatch(program, {s.analysis_script});
    record += "analysis " + after + "\n";
    std::printf("submitted: analysis job %s\n", after.c_str());
  }
  write_file_atomically(submitted_file(folder).string(), record);
  std::printf("logs in %s; submit again to resume what a time limit or a failure stopped\n",
              (fs::path(plan.folder) / "logs").string().c_str());
  return 0;
}

SweepPlan run_sweep_grid(const SweepOptions& o) {
  const SweepPlan plan = plan_sweep(o, self_executable());
  int failed = 0;
  if (mpi_has_workers()) {
    // a child process could not join the MPI job: the runs go one at a time through rank 0
    std::printf("sweep: %zu runs, %zu to do, one at a time over %d MPI ranks\n",
                plan.run_dirs.size(), plan.jobs.size(), mpi_world().size);
    std::fflush(stdout);
    Progress progress("sweep", static_cast<double>(plan.jobs.size()), "runs");
    for (std::size_t i = 0; i < plan.jobs.size(); ++i) {
      const int code = run_in_process(plan.jobs[i].args, plan.jobs[i].log);
      if (code == 130) throw std::runtime_error("sweep interrupted: run it again to resume");
      if (code != 0) ++failed;
      progress.update(static_cast<double>(i + 1));
    }
  } else {
    std::printf("sweep: %zu runs, %zu to do, %d at a time\n", plan.run_dirs.size(),
                plan.jobs.size(), o.jobs);
    std::fflush(stdout);
    Progress progress("sweep", static_cast<double>(plan.jobs.size()), "runs");
    failed = run_sweep_jobs(plan.jobs, o.jobs,
                            [&](std::size_t done) { progress.update(static_cast<double>(done)); });
  }
  if (failed) throw std::runtime_error(sweep_failure_message(failed, plan));
  return plan;
}

std::string sweep_analysis_folder(const SweepPlan& plan) {
  const std::string folder = (std::filesystem::path(plan.folder) / "analysis").string();
  check_output_folder(folder, true);
  return folder;
}

SlurmAnalysis sweep_analysis_job(const SweepPlan& plan) {
  SlurmAnalysis a;
  a.analyze = {self_executable(), "analyze"};
  a.analyze.insert(a.analyze.end(), plan.run_dirs.begin(), plan.run_dirs.end());
  a.analyze.insert(a.analyze.end(),
                   {"--out", sweep_analysis_folder(plan), "--allow-missing", "--force"});
  return a;
}

}  // namespace ruda
