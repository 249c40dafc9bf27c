// ruda bench --qd, --encoder, --render: what the QD core, the auto-encoder's training and
// rendering cost, printed or as JSON.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/util/progress.h"
#include "tasks/bench/encoder_benchmark.h"
#include "tasks/bench/qd_benchmark.h"
#include "tasks/bench/render_benchmark.h"
#include "tools/bench_options.h"

namespace ruda {
namespace {

void print_archive_costs(const char* label, const QdBenchmarkReport& r, const ArchiveCosts& c) {
  std::printf("%s archive:\n", label);
  std::printf("  refit the normalisation to %d elites         %8.4f s  (median of 5)\n",
              r.archive_size, c.normalisation_fit_s);
  std::printf("  insert %d offspring (refit + encode + add)  %8.4f s\n", r.offspring,
              c.insert_batch_s);
  std::printf("  refill all %d elites (refit + re-add)       %8.4f s\n", r.archive_size,
              c.refill_s);
}

}  // namespace

std::string machine_description() {
  return std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

int run_qd(const BenchOptions& o, const mjModel* m) {
  Progress progress("qd bench", 100, "%");
  QdBenchmarkReport r = run_qd_benchmark(m, o.threads, o.archive_size, o.seed,
                                         [&](double f) { progress.update(100 * f); });
  if (o.json) {
    nlohmann::json j = r;
    j["scaling"] = project_scaling(r, o.cores);
    std::cout << j.dump(2) << "\n";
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
  for (const ScalingRow& row : project_scaling(r, o.cores)) {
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
    std::cout << nlohmann::json(r).dump(2) << "\n";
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
    nlohmann::json j = r;
    j["machine"] = machine_description();
    std::cout << j.dump(2) << "\n";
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

}  // namespace ruda
