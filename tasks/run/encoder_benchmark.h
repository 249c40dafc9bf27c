// The auto-encoder's training alone, profiled: the paper's network on random rows (uniform in
// [-1, 1), as tools/torch_autoencoder_epoch.py gives PyTorch), a fixed number of epochs
// (patience above them), so that epoch times compare with PyTorch's on the same machine.
#pragma once

#include <cstdint>

#include "qd/nn/training_profile.h"

namespace ruda {

struct EncoderBenchmarkReport {
  int rows = 0, epochs = 0, threads = 0;
  double epoch_s = 0;  // the training's wall time over its epochs
  nn::TrainingProfile profile;
};

EncoderBenchmarkReport run_encoder_benchmark(int rows, int epochs, int threads, std::uint64_t seed);

}  // namespace ruda
