// ruda bench: engine throughput against bare stepping, the timestep convergence study, the
// servo's accuracy, and the QD loop's, the encoder's, rendering's and MPI's costs.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/bench/convergence.h"
#include "engine/bench/mpi_bench.h"
#include "engine/bench/servo_accuracy.h"
#include "engine/bench/throughput.h"
#include "engine/mpi/mpi_session.h"
#include "engine/mujoco_model.h"
#include "engine/servo.h"
#include "engine/util/progress.h"
#include "tasks/render/render_benchmark.h"
#include "tasks/run/encoder_benchmark.h"
#include "tasks/run/qd_benchmark.h"
#include "tools/commands.h"

namespace ruda {
namespace {

struct BenchOptions {
  std::string model;
  int threads = 0;
  bool json = false;
  double seconds = 6;
  std::uint64_t seed = 1;
  bool convergence = false;
  bool testspeed = false;
  bool qd = false;
  bool encoder = false;
  int rows = 5000;
  int epochs = 5;
  int batch = 20000;
  bool render = false;
  bool servo = false;                                        // --servo: the servo's accuracy
  std::string against, genome_file, run, select = "top:20";  // --servo's controllers
  bool mpi = false, mpi_round = false;
  std::vector<int> ranks = {1, 2, 3};
  int rounds = 3;
  double episode_seconds = 3;  // --mpi only
  int frames = 60;
  int clip_runs = 3;
  int archive_size = 5000;
  int controllers = 200;
  std::vector<double> timesteps = {0.001, 0.002, 0.004, 0.005, 0.01};
  double reference = 0.0005;
};

std::string machine_description() {
  return std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

int run_throughput(const BenchOptions& o, const mjModel* m) {
  Progress progress("bench", 100, "%");
  ThroughputReport r =
      measure_throughput(m, o.threads, o.seconds, o.seed, o.testspeed ? o.model : std::string(),
                         [&](double f) { progress.update(100 * f); });
  if (o.json) {
    nlohmann::json j = {{"steps_per_s", r.steps_per_s},
                        {"evals_per_s", r.evals_per_s},
                        {"threads", r.threads},
                        {"timestep", r.timestep},
                        {"contacts_per_step", r.contacts_per_step},
                        {"solver_iterations_per_step", r.solver_iterations},
                        {"mj_step_steps_per_s", r.mj_step_steps_per_s},
                        {"mj_step_contacts_per_step", r.mj_step_contacts_per_step},
                        {"mj_step_solver_iterations_per_step", r.mj_step_solver_iterations},
                        {"ratio_to_mj_step", r.ratio_to_mj_step()},
                        {"bare_steps_per_s", r.bare_steps_per_s},
                        {"bare_solver_iterations_per_step", r.bare_solver_iterations},
                        {"bare_contacts_per_step", r.bare_contacts_per_step},
                        {"ratio_to_bare", r.ratio()},
                        {"neutral_steps_per_s", r.neutral_steps_per_s},
                        {"neutral_contacts_per_step", r.neutral_contacts_per_step},
                        {"neutral_ratio_to_bare", r.neutral_ratio()},
                        {"rounds", r.rounds},
                        {"testspeed_steps_per_s", r.testspeed_steps_per_s},
                        {"humanoid_testspeed_steps_per_s", r.humanoid_testspeed_steps_per_s},
                        {"evaluations", r.evaluations},
                        {"mujoco_version", mujoco_version()},
                        {"machine", machine_description()}};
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

nlohmann::json row_to_json(const ConvergenceRow& r) {
  auto st = [](const ErrorStats& e) {
    return nlohmann::json{{"median", e.median}, {"p90", e.p90}};
  };
  return {{"timestep", r.timestep},
          {"steps_per_s", r.steps_per_s},
          {"evals_per_s", r.evals_per_s},
          {"invalid", r.invalid},
          {"xy_error_0_5s", st(r.xy_early)},
          {"xy_error", st(r.xy)},
          {"yaw_error", st(r.yaw)},
          {"duty_error", st(r.duty)},
          {"ks_distance", r.ks_distance},
          {"ks_duty", r.ks_duty},
          {"standing_height", r.standing_height}};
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
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& r : s.rows) rows.push_back(row_to_json(r));
    std::cout << nlohmann::json{{"reference_timestep", s.reference_timestep},
                                {"controllers", s.controllers},
                                {"reference_invalid", s.reference_invalid},
                                {"reference_standing_height", s.reference_standing_height},
                                {"floor", row_to_json(s.floor)},
                                {"rows", rows}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf(
      "%d random controllers (seed %llu) against dt = %g s (%d invalid there; standing "
      "height %.4f m)\nerrors as median / 90th percentile; KS: two-sample "
      "Kolmogorov-Smirnov statistic against the reference (5%% critical value %.3f)\n\n",
      s.controllers, static_cast<unsigned long long>(o.seed), s.reference_timestep,
      s.reference_invalid, s.reference_standing_height, 1.358 * std::sqrt(2.0 / s.controllers));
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
const std::vector<int> kScalingCores = {2, 32, 128, 512, 2048};

nlohmann::json scaling_json(const std::vector<ScalingRow>& rows) {
  nlohmann::json out = nlohmann::json::array();
  for (const ScalingRow& row : rows) {
    out.push_back({{"cores", row.cores},
                   {"run_s", row.run_s},
                   {"serial_share", row.serial_share},
                   {"protocol_s", row.protocol_s},
                   {"runs_at_once", row.runs_at_once},
                   {"cores_per_run", row.cores_per_run}});
  }
  return out;
}

nlohmann::json archive_costs_json(const ArchiveCosts& c) {
  return {{"normalisation_fit_s", c.normalisation_fit_s},
          {"insert_batch_s", c.insert_batch_s},
          {"refill_s", c.refill_s}};
}

void print_archive_costs(const char* label, const QdBenchmarkReport& r, const ArchiveCosts& c) {
  std::printf("%s archive:\n", label);
  std::printf("  refit the normalisation to %d elites         %8.4f s  (median of 5)\n",
              r.archive_size, c.normalisation_fit_s);
  std::printf("  insert %d offspring (refit + encode + add)  %8.4f s\n", r.offspring,
              c.insert_batch_s);
  std::printf("  refill all %d elites (refit + re-add)       %8.4f s\n", r.archive_size,
              c.refill_s);
}

int run_qd(const BenchOptions& o, const mjModel* m) {
  Progress progress("qd bench", 100, "%");
  QdBenchmarkReport r = run_qd_benchmark(m, o.threads, o.archive_size, o.seed,
                                         [&](double f) { progress.update(100 * f); });
  if (o.json) {
    std::cout << nlohmann::json{{"archive_size", r.archive_size},
                                {"offspring", r.offspring},
                                {"buffer_size", r.buffer_size},
                                {"threads", r.threads},
                                {"evals_per_s", r.evals_per_s},
                                {"euclidean", archive_costs_json(r.euclidean)},
                                {"relevance", archive_costs_json(r.relevance)},
                                {"first_training_s", r.first_training_s},
                                {"first_training_epochs", r.first_training_epochs},
                                {"update_training_s", r.update_training_s},
                                {"update_training_epochs", r.update_training_epochs},
                                {"iterations", r.iterations},
                                {"encoder_updates", r.encoder_updates},
                                {"projected_run_s", r.projected_run_s},
                                {"simulation_s", r.simulation_s},
                                {"archive_s", r.archive_s},
                                {"encoder_s", r.encoder_s},
                                {"simulation_share", r.simulation_share},
                                {"archive_share", r.archive_share},
                                {"encoder_share", r.encoder_share},
                                {"scaling", scaling_json(project_scaling(r, kScalingCores))}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf("archive of %d elites, %d threads, simulation %.1f evaluations/s\n", r.archive_size,
              r.threads, r.evals_per_s);
  print_archive_costs("Euclidean (AURORA)", r, r.euclidean);
  print_archive_costs("relevance to a buffer of 200 (RUDA)", r, r.relevance);
  std::printf("auto-encoder, first training           %8.2f s  (%d epochs)\n", r.first_training_s,
              r.first_training_epochs);
  std::printf("auto-encoder, later update + re-encode %8.2f s  (%d epochs)\n", r.update_training_s,
              r.update_training_epochs);
  std::printf(
      "projected %d-iteration RUDA run: %.0f s; simulation %.1f %%, archive %.1f %%, encoder "
      "%.1f %% (%d updates)\n",
      r.iterations, r.projected_run_s, 100 * r.simulation_share, 100 * r.archive_share,
      100 * r.encoder_share, r.encoder_updates);
  std::printf("projected on more worker cores (serial parts as measured here):\n");
  std::printf("  %6s  %10s  %8s  %14s  %s\n", "cores", "one run", "serial", "150 runs",
              "(runs at once x cores each)");
  for (const ScalingRow& row : project_scaling(r, kScalingCores)) {
    // the protocol in days, or in hours when it takes less than two days
    const bool days = row.protocol_s >= 2 * 86400;
    std::printf("  %6d  %8.2f h  %6.1f %%  %10.1f %-4s  (%d x %d)\n", row.cores, row.run_s / 3600,
                100 * row.serial_share, row.protocol_s / (days ? 86400 : 3600), days ? "days" : "h",
                row.runs_at_once, row.cores_per_run);
  }
  return 0;
}

int run_encoder(const BenchOptions& o) {
  const EncoderBenchmarkReport r =
      run_encoder_benchmark(o.rows, o.epochs, o.batch, o.threads, o.seed);
  if (o.json) {
    nlohmann::json layers = nlohmann::json::array();
    for (const auto& l : r.profile.layers) {
      layers.push_back(
          {{"name", l.name}, {"forward_s", l.forward_s}, {"backward_s", l.backward_s}});
    }
    std::cout << nlohmann::json{{"rows", r.rows},
                                {"epochs", r.epochs},
                                {"batch", r.batch},
                                {"threads", r.threads},
                                {"epoch_s", r.epoch_s},
                                {"layers", layers},
                                {"lanes_s", r.profile.lanes_s},
                                {"packing_s", r.profile.packing_s},
                                {"batch_gradient_s", r.profile.batch_gradient_s},
                                {"gradient_sum_s", r.profile.gradient_sum_s},
                                {"optimiser_s", r.profile.optimiser_s},
                                {"validation_s", r.profile.validation_s},
                                {"other_s", r.profile.other_s},
                                {"total_s", r.profile.total_s},
                                {"training_gflop", r.profile.training_flop / 1e9},
                                {"validation_gflop", r.profile.validation_flop / 1e9},
                                {"gflop_per_s", r.profile.flops_per_s() / 1e9},
                                {"machine_gemm_gflop_per_s", r.gemm_flops_per_s / 1e9},
                                {"share_of_gemm_rate", r.gemm_share}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf("%s", nn::format_profile(r.profile).c_str());
  std::printf(
      "this machine's float product on %d threads (Eigen, 768^3 each): %.1f GFLOP/s; the "
      "training's products ran at %.0f %% of it\n",
      r.threads, r.gemm_flops_per_s / 1e9, 100 * r.gemm_share);
  std::printf("auto-encoder: %d threads, %d rows, %d epochs in batches of %d: %.3f s an epoch\n",
              r.threads, r.rows, r.epochs, r.batch, r.epoch_s);
  return 0;
}

int run_render(const BenchOptions& o, const mjModel* m) {
  Progress progress("render bench", 100, "%");
  RenderBenchmarkReport r =
      run_render_benchmark(m, {{640, 480}, {1280, 720}}, {"draft", "standard", "high"}, o.frames,
                           o.clip_runs, o.seed, [&](double f) { progress.update(100 * f); });
  if (o.json) {
    nlohmann::json sizes = nlohmann::json::array();
    for (const auto& s : r.sizes) {
      sizes.push_back({{"quality", s.quality},
                       {"width", s.width},
                       {"height", s.height},
                       {"frames", s.frames},
                       {"frames_per_s", s.frames_per_s}});
    }
    std::cout << nlohmann::json{{"render", sizes},
                                {"clip_frames", r.clip_frames},
                                {"clip_runs", r.clip_runs},
                                {"clip_wall_s", r.clip_wall_s},
                                {"clip_frames_per_s", r.clip_frames_per_s},
                                {"machine", machine_description()}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf("offscreen rendering (OSMesa, %s): draw + caption + read back, median of %d frames\n",
              machine_description().c_str(), o.frames);
  for (const auto& s : r.sizes) {
    std::printf("  %-8s  %4d x %-4d  %6.1f frames/s\n", s.quality.c_str(), s.width, s.height,
                s.frames_per_s);
  }
  std::printf(
      "3 s clip at 30 frames/s, 640 x 480, standard (replay, render, H.264): %.2f s wall, "
      "%.1f frames/s (median of %d)\n",
      r.clip_wall_s, r.clip_frames_per_s, r.clip_runs);
  return 0;
}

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
