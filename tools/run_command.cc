// ruda run: one experiment (a task and a variant) into a run folder, resumable.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/util/progress.h"
#include "engine/util/text_quoting.h"
#include "tasks/run/experiment.h"
#include "tools/commands.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};

extern "C" void request_stop(int) { g_stop.store(true); }

struct RunOptions {
  std::string task, variant, out, config_file, resume, model, engine, collision, floor;
  int iterations = 0, threads = 0;
  std::uint64_t seed = 0;
  CLI::Option *task_opt, *variant_opt, *iterations_opt, *seed_opt, *threads_opt, *model_opt,
      *engine_opt, *collision_opt, *floor_opt;
};

// a progress line on a terminal; a plain line every 30 s in a log
class RunDisplay {
 public:
  void operator()(const RunProgress& p) {
    const IterationStats& s = *p.stats;
    const int done = s.iteration + 1;
    const auto now = std::chrono::steady_clock::now();
    clock_.update(s.iteration);  // from the first iteration this process saw (a resume's)
    char line[256];
    std::snprintf(line, sizeof line,
                  "iteration %d/%d  archive %zu  %.1f evals/s  task %.4g  container %.4g  ETA %s",
                  done, p.iterations, s.archive_size, s.evals_per_s, p.task_score,
                  p.container_score,
                  format_duration(clock_.seconds_left(p.iterations - 1)).c_str());
    if (tty_) {
      if (now - last_ < std::chrono::milliseconds(200) && done < p.iterations) return;
      std::fprintf(stderr, "\r\033[K%s", line);
    } else {
      if (now - last_ < std::chrono::seconds(30) && done < p.iterations) return;
      std::fprintf(stderr, "%s\n", line);
    }
    last_ = now;
    std::fflush(stderr);
  }
  ~RunDisplay() {
    if (tty_) std::fputs("\n", stderr);
  }

 private:
  bool tty_ = isatty(STDERR_FILENO);
  RateClock clock_;
  std::chrono::steady_clock::time_point last_{};
};

// a new run's configuration: the --config file, then the options given
RunConfig new_run_config(const RunOptions& o) {
  RunConfig config;
  if (!o.config_file.empty()) read_config_file(o.config_file, config);
  if (*o.task_opt) config.task = o.task;
  if (*o.variant_opt) config.variant = o.variant;
  if (*o.iterations_opt) config.iterations = o.iterations;
  if (*o.seed_opt) config.seed = o.seed;
  if (*o.model_opt) config.model = o.model;
  if (*o.engine_opt) config.engine = o.engine;
  if (*o.collision_opt) config.dart_collision = o.collision;
  if (*o.floor_opt) config.dart_floor = o.floor;
  if ((*o.collision_opt || *o.floor_opt) && !config.on_dart()) {
    throw std::invalid_argument(
        std::string(*o.floor_opt ? "--floor" : "--collision") +
        " is DART's: give --engine dart (or \"engine\": \"dart\" in --config)");
  }
  if (config.model.empty()) config.model = default_model_path();
  config.validate();
  return config;
}

int run_experiment(const RunOptions& o) {
  // resolve the configuration and the folder
  RunConfig config;
  std::string dir;
  if (!o.resume.empty()) {
    dir = o.resume;
    if (!RunFolder(dir).read_resumed_config(config)) {
      std::printf("%s: finished already; nothing to do\n", dir.c_str());
      return 0;
    }
  } else {
    config = new_run_config(o);
    dir = o.out.empty() ? default_run_folder(config) : o.out;
  }
  if (*o.threads_opt) config.threads = o.threads;  // never changes results

  // load (before touching the folder, so a bad model leaves nothing behind)
  Experiment experiment(config, dir);
  if (o.resume.empty()) {
    RunFolder(dir).prepare_new();
    experiment.start();
  } else {
    experiment.resume();
  }

  // run, with a final checkpoint on SIGINT / SIGTERM
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
  bool finished;
  try {
    RunDisplay display;
    finished = experiment.run(std::ref(display), &g_stop);
  } catch (const std::exception& e) {
    // an MPI worker that stopped answering, a full disk: what was done up to the last
    // checkpoint is kept
    throw std::runtime_error(std::string(e.what()) +
                             "; continue from the last checkpoint with: ruda run --resume " +
                             shell_quoted(dir));
  }
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
  if (!finished) {
    std::fprintf(stderr,
                 "interrupted at iteration %d: checkpoint written; continue with: ruda run "
                 "--resume %s\n",
                 experiment.loop().next_iteration(), shell_quoted(dir).c_str());
    return 130;
  }

  // summary
  std::printf(
      "%s on %s: task score %.6g, container score %.6g, archive %zu, %ld evaluations "
      "(%ld invalid)\n",
      config.variant.c_str(), config.task.c_str(), experiment.task_score(),
      experiment.container_score(), experiment.loop().archive().size(),
      experiment.loop().evaluations(), experiment.loop().invalid_evaluations());
  std::printf("results in %s\n", dir.c_str());
  return 0;
}

}  // namespace

CommandAction add_run_command(CLI::App& app) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* sub = app.add_subcommand(
      "run", "run one experiment (a task and a variant) into a run folder; --resume continues one");
  o->task_opt =
      sub->add_option("--task", o->task, "navigation, forward or halfroll (default forward)")
          ->check(CLI::IsMember(task_names()));
  o->variant_opt =
      sub->add_option("--variant", o->variant, "ruda, aurora, rmes, mes or hc (default ruda)")
          ->check(CLI::IsMember(variant_names()));
  o->iterations_opt = sub->add_option("--iterations", o->iterations, "iterations (default 15000)")
                          ->check(CLI::Range(1, 1000000000));
  o->seed_opt =
      sub->add_option("--seed", o->seed, "the run's seed (default 0)")->check(seed_check());
  o->threads_opt = sub->add_option("--threads", o->threads, "simulation threads (0: one per core)")
                       ->check(CLI::Range(0, 1024));
  o->model_opt = sub->add_option("--model", o->model, "MJCF model (default models/hexapod.xml)");
  o->engine_opt = sub->add_option("--engine", o->engine,
                                  "simulator: mujoco (default) or dart (the paper's; slower)")
                      ->check(CLI::IsMember(engine_names()));
  o->collision_opt =
      sub->add_option(
             "--collision", o->collision,
             "with --engine dart: its collision detector, bullet (default), ode, fcl, dart")
          ->check(dart_collision_check());
  o->floor_opt = sub->add_option("--floor", o->floor,
                                 "with --engine dart: its floor, box (default, the lab's) or plane")
                     ->check(dart_floor_check());
  add_mpi_timeout_option(sub);
  sub->add_option("--out", o->out,
                  "run folder (default results/TASK-VARIANT-sSEED-DATE); must be new or empty");
  sub->add_option(
      "--config", o->config_file,
      "JSON file overriding any parameter (see config.json in a run folder for every key)");
  auto* resume = sub->add_option("--resume", o->resume,
                                 "continue the run in this folder from its last checkpoint");
  for (CLI::Option* opt : {o->task_opt, o->variant_opt, o->iterations_opt, o->seed_opt,
                           o->model_opt, o->engine_opt, o->collision_opt, o->floor_opt}) {
    resume->excludes(opt);
  }
  resume->excludes(sub->get_option("--out"));
  resume->excludes(sub->get_option("--config"));
  return [o] { return run_experiment(*o); };
}

}  // namespace ruda
