// A sweep: a grid of runs (tasks x variants x seeds) in one folder, resumable: a finished run is
// kept, an interrupted one resumed from its checkpoint, one that never reached a checkpoint
// started again; a folder there that is not a run (files and no config.json) is refused, never
// replaced. Each run is `ruda run` in a process of its own, its output in logs/.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ruda {

struct SweepOptions {
  std::vector<std::string> tasks = {"forward"}, variants = {"ruda", "aurora"};
  std::vector<std::uint64_t> seeds = {1, 2, 3};
  int iterations = 100, jobs = 1;
  int threads = 0;          // per run; 0: the machine's cores shared among `jobs` runs at a time
  std::string out, config;  // out: default results/sweep; config: applied to every run
  std::string engine;       // mujoco or dart; empty: the config's (mujoco by default)
};

// one `ruda run` still to do: its arguments (the binary first) and its log file
struct SweepJob {
  std::vector<std::string> args;
  std::string log;
};

struct SweepPlan {
  std::string folder;                 // runs/, logs/, analysis/
  std::vector<std::string> run_dirs;  // every run of the grid, finished or not, in grid order
  std::vector<SweepJob> jobs;         // the runs to start or resume
  int threads_per_run = 1;            // options.threads, or the cores shared among `jobs` runs
};

// checks the options (task and variant names, the configuration file) before anything starts,
// creates the folders, removes runs that never reached a checkpoint, and lists what is to do;
// ruda is the binary the runs use. throws std::invalid_argument / std::runtime_error
SweepPlan plan_sweep(const SweepOptions& options, const std::string& ruda);

// runs the jobs as child processes, at most `at_once` at a time; progress(done) after each
// finishes. returns how many failed (a non-zero exit)
int run_sweep_jobs(const std::vector<SweepJob>& jobs, int at_once,
                   const std::function<void(std::size_t)>& progress = {});

// the error for failed runs: where their logs are and how to resume
std::string sweep_failure_message(int failed, const SweepPlan& plan);

}  // namespace ruda
