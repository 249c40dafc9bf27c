#include "tasks/run/sweep.h"

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "engine/util/child_process.h"
#include "tasks/run/run_config.h"
#include "tasks/run/run_folder.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// throws when a list names one value twice
template <typename T>
void refuse_repeats(const std::vector<T>& values, const char* what) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (values[i] == values[j]) {
        std::ostringstream v;
        v << values[i];
        throw std::invalid_argument(std::string(what) + " " + v.str() +
                                    " is given twice: each run once");
      }
    }
  }
}

}  // namespace

SweepPlan plan_sweep(const SweepOptions& o, const std::string& ruda) {
  for (const auto& t : o.tasks) parse_task(t);
  for (const auto& v : o.variants) parse_variant(v);
  RunConfig base;  // what a new run of the sweep starts from, before its own options
  if (!o.config.empty()) read_config_file(o.config, base);
  if (!o.engine.empty()) check_engine_name(o.engine);
  if (o.iterations < 1 || o.jobs < 1) {
    throw std::invalid_argument("--iterations and --jobs must be at least 1");
  }
  if (o.threads < 0) throw std::invalid_argument("threads per run must be at least 1");
  // a run named twice would be planned twice into one folder
  refuse_repeats(o.tasks, "task");
  refuse_repeats(o.variants, "variant");
  refuse_repeats(o.seeds, "seed");
  SweepPlan plan;
  const fs::path out = o.out.empty() ? fs::path("results/sweep") : fs::path(o.out);
  plan.folder = out.string();
  fs::create_directories(out / "runs");
  fs::create_directories(out / "logs");
  plan.threads_per_run = o.threads > 0
                             ? o.threads
                             : static_cast<int>(std::max(1u, std::thread::hardware_concurrency() /
                                                                 static_cast<unsigned>(o.jobs)));
  const std::string threads = std::to_string(plan.threads_per_run);
  // every run folder is checked before any is removed, so a refused sweep removes nothing
  struct PlannedRun {
    std::string task, variant, name, dir;
    std::uint64_t seed;
    RunState state;
  };
  std::vector<PlannedRun> runs;
  for (const auto& t : o.tasks) {
    for (const auto& v : o.variants) {
      for (auto seed : o.seeds) {
        const std::string name = t + "-" + v + "-s" + std::to_string(seed);
        const std::string dir = (out / "runs" / name).string();
        const RunFolder run(dir);
        const RunState state = run.state();
        // a folder is replaced only when it holds nothing but what a run's start writes
        if (state == RunState::kNotARun) {
          throw std::invalid_argument(dir +
                                      " holds files and no config.json, so it is not a run: "
                                      "the sweep will not replace it; move it or give the sweep "
                                      "another --out");
        }
        // a run kept or resumed must be of this robot revision (a grid is one robot's), on
        // the engine asked for (a grid is one engine's) and, on DART, on the floor new runs get
        if (state == RunState::kFinished || state == RunState::kUnfinished) {
          const int revision = config_file_robot_revision(run.config().string());
          if (revision != kRobotRevision) {
            throw std::invalid_argument(
                dir + " was run on robot revision " + std::to_string(revision) + ", not " +
                std::to_string(kRobotRevision) + " (CHANGELOG.md): give the sweep another --out");
          }
          RunConfig c;
          read_run_config_file(run.config().string(), c);
          if (!o.engine.empty() && c.engine != o.engine) {
            throw std::invalid_argument(dir + " was run on " + c.engine + ", not " + o.engine +
                                        ": give the sweep another --out");
          }
          if (c.on_dart() && c.dart_floor != base.dart_floor) {
            throw std::invalid_argument(dir + " was run on DART's " + c.dart_floor +
                                        " floor, not " + base.dart_floor +
                                        " (CHANGELOG.md): give the sweep another --out");
          }
        }
        runs.push_back({t, v, name, dir, seed, state});
      }
    }
  }
  for (const auto& r : runs) {
    plan.run_dirs.push_back(r.dir);
    if (r.state == RunState::kFinished) continue;
    std::vector<std::string> args = {ruda, "run"};
    if (r.state == RunState::kUnfinished) {
      args.insert(args.end(), {"--resume", r.dir, "--threads", threads});
    } else {
      fs::remove_all(r.dir);  // new, or stopped before its first checkpoint: starts over
      args.insert(args.end(),
                  {"--task", r.task, "--variant", r.variant, "--seed", std::to_string(r.seed),
                   "--iterations", std::to_string(o.iterations), "--threads", threads});
      if (!o.config.empty()) args.insert(args.end(), {"--config", o.config});
      if (!o.engine.empty()) args.insert(args.end(), {"--engine", o.engine});
      args.insert(args.end(), {"--out", r.dir});
    }
    plan.jobs.push_back({args, (out / "logs" / (r.name + ".log")).string()});
  }
  return plan;
}

int run_sweep_jobs(const std::vector<SweepJob>& jobs, int at_once,
                   const std::function<void(std::size_t)>& progress) {
  std::vector<ChildProcess> children;  // every run started, the finished ones reaped
  children.reserve(jobs.size());
  int running = 0, failed = 0;
  std::size_t done = 0;
  while (done < jobs.size()) {
    while (running < at_once && children.size() < jobs.size()) {
      // the run's stdin stays this process's, so a terminal's ^C reaches the runs as the sweep
      const SweepJob& job = jobs[children.size()];
      children.emplace_back(job.args, ChildOptions{ChildStream::kInherit, ChildStream::kLog,
                                                   ChildStream::kLog, job.log, ""});
      ++running;
    }
    const std::size_t ended = wait_for_any(children);
    if (children[ended].wait() != 0) ++failed;
    --running;
    ++done;
    if (progress) progress(done);
  }
  return failed;
}

std::string sweep_failure_message(int failed, const SweepPlan& plan) {
  return std::to_string(failed) + " run(s) failed: see " +
         (fs::path(plan.folder) / "logs").string() + "; run the sweep again to resume them";
}

}  // namespace ruda
