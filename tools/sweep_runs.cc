#include "tools/sweep_runs.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>

#include "engine/mpi/mpi_session.h"
#include "engine/util/child_process.h"
#include "engine/util/progress.h"
#include "tools/commands.h"

namespace ruda {
namespace {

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

}  // namespace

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

}  // namespace ruda
