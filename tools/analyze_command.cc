// ruda analyze: the paper's figures and statistics from run folders; ruda sweep: a grid of runs,
// then its analysis.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <thread>

#include "engine/mpi/mpi_session.h"
#include "engine/util/child_process.h"
#include "engine/util/progress.h"
#include "tasks/analysis/analysis.h"
#include "tasks/run/run_config.h"
#include "tasks/run/sweep.h"
#include "tools/commands.h"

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
  const SweepPlan plan = plan_sweep(o, self_executable());
  const std::string analysis = (std::filesystem::path(plan.folder) / "analysis").string();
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
  return print_analysis(analyze_runs(plan.run_dirs, analysis), analysis);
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
  sub->add_option("--engine", o->engine, "simulator of every run: mujoco or dart")
      ->check(CLI::IsMember({"mujoco", "dart"}));
  sub->add_option("--out", o->out, "sweep folder: runs/ and analysis/ (default results/sweep)");
  add_mpi_timeout_option(sub);
  return [o] { return run_sweep(*o); };
}

}  // namespace ruda
