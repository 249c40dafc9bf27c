// The auto-encoder's training alone, profiled: the paper's network on random rows (uniform in
// [-1, 1), as tools/torch_autoencoder_epoch.py gives PyTorch), a fixed number of epochs in
// batches of `batch` rows (the run's default 20000: an epoch one step over the training split;
// patience above the epochs, so every epoch runs), so that epoch times compare with PyTorch's
// on the same machine, and its products' rate with what this machine's cores multiply at best.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>

#include "qd/nn/training_profile.h"

namespace ruda {

struct EncoderBenchmarkReport {
  int rows = 0, epochs = 0, batch = 0, threads = 0;
  double epoch_s = 0;  // the training's wall time over its epochs
  nn::TrainingProfile profile;
  // what this machine's cores multiply at best: measure_gemm_rate on the same threads; the
  // training's products (profile.flops_per_s) run at gemm_share of it
  double gemm_flops_per_s = 0, gemm_share = 0;
};

// `ruda bench --encoder --json`'s object: the profile's parts flattened, GFLOP and GFLOP/s
void to_json(nlohmann::json& j, const EncoderBenchmarkReport& r);

EncoderBenchmarkReport run_encoder_benchmark(int rows, int epochs, int batch, int threads,
                                             std::uint64_t seed);

// floating-point operations a second of one large float product (Eigen's, 768 x 768 by
// 768 x 768) on each of `threads` threads at once, the median of 5 rounds: the rate the
// auto-encoder's products could reach on this machine and build at best
double measure_gemm_rate(int threads);

}  // namespace ruda
