// ruda bench: engine throughput against bare stepping, the timestep convergence study, the
// servo's accuracy and MPI's costs; the options, and the choice among the benchmarks (the QD
// core's, the encoder's and rendering's costs: bench_costs.cc).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/bench/convergence.h"
#include "engine/bench/mpi_bench.h"
#include "engine/bench/servo_accuracy.h"
#include "engine/bench/throughput.h"
#include "engine/mpi/mpi_session.h"
#include "engine/mujoco_model.h"
#include "engine/servo.h"
#include "engine/util/kolmogorov_smirnov.h"
#include "engine/util/progress.h"
#include "tools/bench_options.h"
#include "tools/commands.h"

namespace ruda {
namespace {

int run_throughput(const BenchOptions& o, const mjModel* m) {
  Progress progress("bench", 100, "%");
  ThroughputReport r =
      measure_throughput(m, o.threads, o.seconds, o.seed, o.testspeed ? o.model : std::string(),
                         [&](double f) { progress.update(100 * f); });
  if (o.json) {
    nlohmann::json j = r;
    j["mujoco_version"] = mujoco_version();
    j["machine"] = machine_description();
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("model            %s (timestep %g s)\n", o.model.c_str(), r.timestep);
  std::printf("threads          %d (%s)\n", r.threads, machine_description().c_str());
  std::printf(
      "engine           %.0f steps/s  %.1f evaluations/s  %.2f contacts/step  %.2f solver "
      "iterations/step\n",
      r.steps_per_s, r.evals_per_s, r.contacts_per_step, r.solver_iterations);
  std::printf("bare mj_step     %.0f steps/s  %.2f contacts/step  %.2f solver iterations/step\n",
              r.mj_step_steps_per_s, r.mj_step_contacts_per_step, r.mj_step_solver_iterations);
  std::printf("bare servo step  %.0f steps/s  %.2f contacts/step  %.2f solver iterations/step\n",
              r.bare_steps_per_s, r.bare_contacts_per_step, r.bare_solver_iterations);
  if (o.testspeed) {
    std::printf("mujoco-testspeed %.0f mj_step/s  (%s 20000 %d; no flush-to-zero)\n",
                r.testspeed_steps_per_s, o.model.c_str(), r.threads);
    std::printf("mujoco-testspeed %.0f mj_step/s  on MuJoCo's humanoid (%s)\n",
                r.humanoid_testspeed_steps_per_s, kHumanoidModel);
  }
  std::printf("engine, neutral  %.0f steps/s  %.2f contacts/step (the bare loop's workload)\n",
              r.neutral_steps_per_s, r.neutral_contacts_per_step);
  std::printf(
      "ratio            %.3f engine / bare mj_step; %.3f random / bare servo step, %.3f neutral / "
      "bare servo step (medians of %d alternating rounds, %ld random evaluations)\n",
      r.ratio_to_mj_step(), r.ratio(), r.neutral_ratio(), r.rounds, r.evaluations);
  return 0;
}

void print_row(const char* label, const ConvergenceRow& r) {
  std::printf(
      "| %s | %.4f / %.4f | %.3f / %.3f | %.2f / %.2f | %.3f / %.3f | %.3f | %.3f | %.4f | %d | "
      "%.0f | %.1f |\n",
      label, r.xy_early.median, r.xy_early.p90, r.xy.median, r.xy.p90, r.yaw.median, r.yaw.p90,
      r.duty.median, r.duty.p90, r.ks_distance, r.ks_duty, r.standing_height, r.invalid,
      r.steps_per_s, r.evals_per_s);
}

int run_convergence(const BenchOptions& o, const mjModel* m) {
  Progress progress("convergence", 100, "%");
  ConvergenceStudy s =
      run_convergence_study(m, o.timesteps, o.reference, o.controllers, o.seed, o.threads,
                            [&](double f) { progress.update(100 * f); });
  if (o.json) {
    std::cout << nlohmann::json(s).dump(2) << "\n";
    return 0;
  }
  std::printf(
      "%d random controllers (seed %llu) against dt = %g s (%d invalid there; standing "
      "height %.4f m)\nerrors as median / 90th percentile; KS: two-sample "
      "Kolmogorov-Smirnov statistic against the reference (5%% critical value %.3f)\n\n",
      s.controllers, static_cast<unsigned long long>(o.seed), s.reference_timestep,
      s.reference_invalid, s.reference_standing_height,
      ks_critical_value(s.controllers - s.reference_invalid, s.controllers - s.reference_invalid));
  std::printf(
      "| dt (s) | xy err at 0.5 s (m) | final xy err (m) | final yaw err (rad) | "
      "duty err | KS dist | KS duty | standing z (m) | invalid | mj_step/s | evals/s |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::string floor_label = std::to_string(s.floor.timestep).substr(0, 7) + " (floor)";
  print_row(floor_label.c_str(), s.floor);
  for (const auto& r : s.rows) {
    char label[32];
    std::snprintf(label, sizeof label, "%g", r.timestep);
    print_row(label, r);
  }
  return 0;
}

// the worker core counts the --qd benchmark projects to
// the servo's accuracy on the controllers, on --model and, with --against, on another model
int run_servo(const BenchOptions& o) {
  const Controllers c =
      load_controllers(o.run, o.select, o.genome_file, o.controllers, o.seed, o.model);
  // each controller's tracking errors are kept for their quantile: 4 bytes a servo-step
  check_batch_fits(static_cast<long long>(c.genomes.size()), 700 * kServos * 12, "--controllers");
  ServoComparison comparison{c.source, {c.model}, {}};
  if (!o.against.empty()) comparison.models.push_back(o.against);
  for (const auto& path : comparison.models) {
    ModelPtr m = load_model(path);
    comparison.rows.push_back(measure_servo_accuracy(m.get(), c.genomes, o.threads));
  }
  if (o.json) {
    std::cout << nlohmann::json(comparison).dump(2) << "\n";
  } else {
    std::cout << servo_comparison_table(comparison);
  }
  return 0;
}

// the options of the QD, encoder and render benchmarks
void add_cost_options(CLI::App* sub, BenchOptions& o) {
  sub->add_flag("--qd", o.qd,
                "measure archive insertion, refill and auto-encoder training at --archive-size");
  sub->add_flag("--encoder", o.encoder,
                "profile the auto-encoder's training on --rows random rows for --epochs epochs "
                "(tools/torch_autoencoder_epoch.py times PyTorch on the same work)");
  sub->add_option("--rows", o.rows, "rows the --encoder benchmark trains on")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  sub->add_option("--epochs", o.epochs, "epochs of the --encoder benchmark")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  sub->add_option("--batch", o.batch,
                  "the --encoder benchmark's batch (the run's default: the whole training split)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  sub->add_option("--archive-size", o.archive_size, "elites in the --qd benchmark's archive")
      ->check(CLI::Range(100, 100000))
      ->capture_default_str();
  sub->add_option("--cores", o.cores,
                  "worker cores the --qd benchmark projects a run and the paper's protocol onto")
      ->check(CLI::Range(1, 1000000))
      ->delimiter(',')
      ->capture_default_str();
  sub->add_flag("--render", o.render,
                "measure offscreen rendering at 640x480 and 1280x720, and a whole 3 s clip");
  sub->add_option("--frames", o.frames, "frames timed per size in the --render benchmark")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  sub->add_option("--clip-runs", o.clip_runs, "clips timed in the --render benchmark")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
}

// the options of the servo's accuracy and of the timestep study
void add_physics_options(CLI::App* sub, BenchOptions& o) {
  sub->add_flag("--servo", o.servo,
                "the servo's accuracy (limits, tracking, back-driving, solver iterations) on "
                "--controllers random controllers, --genomes FILE or --run DIR's --select "
                "elites; --against MODEL runs them on a second model too and compares where they "
                "end (KS)");
  sub->add_option("--against", o.against, "with --servo: a second model file to compare with");
  sub->add_option("--genomes", o.genome_file, "with --servo: controllers from a genome file");
  sub->add_option("--run", o.run, "with --servo: elites of a finished run (on its model)");
  sub->add_option("--select", o.select, "with --servo --run: which elites (as ruda render)")
      ->capture_default_str();
  sub->add_flag("--convergence", o.convergence,
                "run the timestep convergence study instead of the throughput benchmark");
  sub->add_option("--controllers", o.controllers, "random controllers in the study and in --servo")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  sub->add_option("--timesteps", o.timesteps, "timesteps to compare (s)")
      ->delimiter(',')
      ->check(CLI::Range(1e-5, 0.1))
      ->capture_default_str();
  sub->add_option("--reference", o.reference, "reference timestep (s)")
      ->check(CLI::Range(1e-5, 0.1))
      ->capture_default_str();
}

// the options of the MPI benchmark
void add_mpi_options(CLI::App* sub, BenchOptions& o) {
  sub->add_flag("--mpi", o.mpi,
                "evaluations/s locally and under mpirun with --ranks ranks on the same cores, "
                "and the MPI traffic per evaluation");
  sub->add_option("--ranks", o.ranks, "MPI ranks to measure with --mpi")
      ->delimiter(',')
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  sub->add_option("--rounds", o.rounds, "alternating rounds of the --mpi benchmark")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  sub->add_option("--episode-seconds", o.episode_seconds,
                  "with --mpi: episodes cut to this length, local and MPI alike, so that "
                  "evaluations are cheap enough to expose rank 0's cost per evaluation")
      ->check(CLI::Range(0.005, 3.0))
      ->capture_default_str();
  // one measurement of --mpi, in a process of its own (under mpirun or not)
  sub->add_flag("--mpi-round", o.mpi_round)->group("");
  add_mpi_timeout_option(sub);
}

// the benchmark the options chose
int run_bench(const BenchOptions& o) {
  if (!o.servo && (!o.against.empty() || !o.genome_file.empty() || !o.run.empty())) {
    throw std::invalid_argument("--against, --genomes and --run are for --servo");
  }
  if (o.episode_seconds < 3 && !o.mpi && !o.mpi_round) {
    throw std::runtime_error("--episode-seconds is for --mpi only");
  }
  const MpiBenchOptions mpi{o.model, o.threads, o.seconds, o.seed,
                            o.json,  o.ranks,   o.rounds,  o.episode_seconds};
  if (o.mpi && !mpi_has_workers()) return run_mpi_bench(mpi);
  ModelPtr m = load_model(o.model);
  if (o.mpi_round || o.mpi) return run_mpi_bench_round(mpi, m.get());
  if (mpi_has_workers()) throw std::runtime_error("under mpirun, ruda bench measures only --mpi");
  if (o.qd) return run_qd(o, m.get());
  if (o.encoder) return run_encoder(o);
  if (o.render) return run_render(o, m.get());
  if (o.servo) return run_servo(o);
  return o.convergence ? run_convergence(o, m.get()) : run_throughput(o, m.get());
}

}  // namespace

CommandAction add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand(
      "bench", "measure evaluations/s against bare stepping, or run the timestep study");
  add_threads_option(sub, o->threads);
  add_model_option(sub, o->model);
  sub->add_flag("--json", o->json, "print one JSON object");
  sub->add_option("--seconds", o->seconds, "approximate duration of the throughput measurement")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "seed of the random controllers")
      ->check(seed_check())
      ->capture_default_str();
  sub->add_flag("--testspeed", o->testspeed,
                "also run mujoco-testspeed (libmujoco-samples) on the model and on MuJoCo's "
                "humanoid in every round");
  add_cost_options(sub, *o);
  add_physics_options(sub, *o);
  add_mpi_options(sub, *o);
  return [o] { return run_bench(*o); };
}

}  // namespace ruda
