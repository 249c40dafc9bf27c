#include "tasks/run/encoder_benchmark.h"

#include "qd/nn/conv_autoencoder.h"

namespace ruda {

EncoderBenchmarkReport run_encoder_benchmark(int rows, int epochs, int threads,
                                             std::uint64_t seed) {
  AutoEncoderConfig config;
  config.max_epochs = epochs;
  config.patience = epochs + 1;  // every epoch runs
  config.threads = threads;
  Rng rng(seed);
  RowMatrix x(rows, config.shape.channels * config.shape.length);
  for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = rng.uniform(-1, 1);
  ConvAutoEncoder encoder(config, rng);
  EncoderBenchmarkReport report;
  const TrainingReport r = encoder.train(x, rng, &report.profile);
  report.rows = rows;
  report.epochs = r.epochs;
  report.threads = report.profile.threads;
  report.epoch_s = r.seconds / r.epochs;
  return report;
}

}  // namespace ruda
