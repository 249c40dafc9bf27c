// ruda analyze: the paper's figures and statistics from run folders; ruda sweep: a grid of runs,
// then its analysis.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <thread>

#include "engine/mpi_session.h"
#include "tasks/analysis.h"
#include "tasks/run_config.h"
#include "tools/commands.h"
#include "tools/progress.h"

extern char** environ;

namespace ruda {
namespace {

namespace fs = std::filesystem;

int print_analysis(const AnalysisSummary& s, const std::string& out) {
  std::printf(
      "%d runs in %d groups: %d figures, %d comparisons\nreport: %s\nresults in %s "
      "(report.md, final.csv, stats.csv, figures/, data/)\n",
      s.runs, s.groups, s.figures, s.comparisons, s.report.c_str(), out.c_str());
  return 0;
}

struct SweepOptions {
  std::vector<std::string> tasks = {"forward"}, variants = {"ruda", "aurora"};
  std::vector<std::uint64_t> seeds = {1, 2, 3};
  int iterations = 100, jobs = 1;
  std::string out, config;
};

// the path of this executable, to run `ruda run` children
std::string self_path() { return fs::read_symlink("/proc/self/exe").string(); }

pid_t spawn(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> copy = args;
  std::vector<char*> argv;
  for (auto& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  // children log to a file each, not to this terminal
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw std::runtime_error("could not start " + args[0]);
  return pid;
}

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

int run_sweep(const SweepOptions& o) {
  // checked arguments: names and the configuration file before any run starts
  for (const auto& t : o.tasks) parse_task(t);
  for (const auto& v : o.variants) parse_variant(v);
  if (!o.config.empty()) {
    RunConfig c;
    read_config_file(o.config, c);
  }
  if (o.iterations < 1 || o.jobs < 1)
    throw std::invalid_argument("--iterations and --jobs must be at least 1");
  const fs::path out = o.out.empty() ? fs::path("results/sweep") : fs::path(o.out);
  fs::create_directories(out / "runs");
  fs::create_directories(out / "logs");

  // every run: finished ones are kept, interrupted ones resumed, the rest started
  struct Job {
    std::vector<std::string> args;
    std::string log;
  };
  std::vector<Job> jobs;
  std::vector<std::string> dirs;
  const int threads = std::max(1u, std::thread::hardware_concurrency() / o.jobs);
  for (const auto& t : o.tasks) {
    for (const auto& v : o.variants) {
      for (auto seed : o.seeds) {
        const std::string dir =
            (out / "runs" / (t + "-" + v + "-s" + std::to_string(seed))).string();
        dirs.push_back(dir);
        if (fs::exists(fs::path(dir) / "summary.json")) continue;
        std::vector<std::string> args = {self_path(), "run"};
        if (fs::exists(fs::path(dir) / "checkpoint.bin")) {
          args.insert(args.end(), {"--resume", dir, "--threads", std::to_string(threads)});
        } else {
          fs::remove_all(dir);  // a run that never reached its first checkpoint starts over
          args.insert(args.end(),
                      {"--task", t, "--variant", v, "--seed", std::to_string(seed), "--iterations",
                       std::to_string(o.iterations), "--threads", std::to_string(threads)});
          if (!o.config.empty()) args.insert(args.end(), {"--config", o.config});
          args.insert(args.end(), {"--out", dir});
        }
        jobs.push_back(
            {args, (out / "logs" / (fs::path(dir).filename().string() + ".log")).string()});
      }
    }
  }

  if (mpi_has_workers()) {
    std::printf("sweep: %zu runs, %zu to do, one at a time over %d MPI ranks\n", dirs.size(),
                jobs.size(), mpi_world().size);
    std::fflush(stdout);
    Progress progress("sweep", static_cast<double>(jobs.size()), "runs");
    int failed = 0;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      const int code = run_in_process(jobs[i].args, jobs[i].log);
      if (code == 130) {
        throw std::runtime_error("sweep interrupted: run it again to resume");
      }
      if (code != 0) ++failed;
      progress.update(static_cast<double>(i + 1));
    }
    if (failed) {
      throw std::runtime_error(std::to_string(failed) + " run(s) failed: see " +
                               (out / "logs").string() + "; run the sweep again to resume them");
    }
    const std::string analysis = (out / "analysis").string();
    return print_analysis(analyze_runs(dirs, analysis), analysis);
  }

  // at most --jobs runs at a time
  std::printf("sweep: %zu runs, %zu to do, %d at a time\n", dirs.size(), jobs.size(), o.jobs);
  std::fflush(stdout);
  {
    Progress progress("sweep", static_cast<double>(jobs.size()), "runs");
    std::size_t next = 0, done = 0;
    int running = 0, failed = 0;
    while (done < jobs.size()) {
      while (running < o.jobs && next < jobs.size()) {
        spawn(jobs[next].args, jobs[next].log);
        ++next;
        ++running;
      }
      int status = 0;
      if (wait(&status) < 0) break;
      --running;
      ++done;
      if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failed;
      progress.update(static_cast<double>(done));
    }
    if (failed) {
      throw std::runtime_error(std::to_string(failed) + " run(s) failed: see " +
                               (out / "logs").string() + "; run the sweep again to resume them");
    }
  }
  const std::string analysis = (out / "analysis").string();
  return print_analysis(analyze_runs(dirs, analysis), analysis);
}

}  // namespace

CommandAction add_analyze_command(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "analyze", "the paper's figures and statistics across replications, from run folders");
  sub->add_option("runs", *dirs, "finished run folders")->required();
  sub->add_option("--out", *out, "output folder (default results/analysis)");
  return [dirs, out] {
    const std::string o = out->empty() ? "results/analysis" : *out;
    return print_analysis(analyze_runs(*dirs, o), o);
  };
}

CommandAction add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "a grid of runs (tasks x variants x seeds), resumable, then ruda analyze on it");
  sub->add_option("--tasks", o->tasks, "tasks")->delimiter(',')->capture_default_str();
  sub->add_option("--variants", o->variants, "variants")->delimiter(',')->capture_default_str();
  sub->add_option("--seeds", o->seeds, "seeds")->delimiter(',')->capture_default_str();
  sub->add_option("--iterations", o->iterations, "iterations per run")->capture_default_str();
  sub->add_option("--jobs", o->jobs,
                  "runs at a time (threads are shared among them); under MPI runs go one at a "
                  "time, each over every rank")
      ->capture_default_str();
  sub->add_option("--config", o->config, "a run configuration applied to every run");
  sub->add_option("--out", o->out, "sweep folder: runs/ and analysis/ (default results/sweep)");
  add_mpi_timeout_option(sub);
  return [o] { return run_sweep(*o); };
}

}  // namespace ruda
