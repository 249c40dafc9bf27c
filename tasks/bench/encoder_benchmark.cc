#include "tasks/bench/encoder_benchmark.h"

#include <omp.h>

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <vector>

#include "qd/nn/conv_autoencoder.h"
#include "qd/variants.h"

namespace ruda {

EncoderBenchmarkReport run_encoder_benchmark(int rows, int epochs, int batch, int threads,
                                             std::uint64_t seed) {
  AutoEncoderConfig config = VariantConfig{}.encoder;  // a RUDA run's network and Adam
  config.batch_size = batch;
  config.max_epochs = epochs;
  config.stopping = EarlyStopping::kPatience;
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
  report.batch = batch;
  report.threads = report.profile.threads;
  report.epoch_s = r.seconds / r.epochs;
  report.gemm_flops_per_s = measure_gemm_rate(report.threads);
  if (report.gemm_flops_per_s > 0) {
    report.gemm_share = report.profile.flops_per_s() / report.gemm_flops_per_s;
  }
  return report;
}

double measure_gemm_rate(int threads) {
  constexpr int kSize = 768, kProducts = 8, kRounds = 5;
  Eigen::setNbThreads(1);  // each thread its own product, as the training's lanes
  std::vector<double> rates;
#pragma omp parallel num_threads(threads)
  {
    const Eigen::MatrixXf a = Eigen::MatrixXf::Constant(kSize, kSize, 0.5f);
    const Eigen::MatrixXf b = Eigen::MatrixXf::Constant(kSize, kSize, 0.25f);
    Eigen::MatrixXf c(kSize, kSize);
    c.noalias() = a * b;  // pages touched, buffers sized
    const int team = omp_get_num_threads();
    for (int round = 0; round < kRounds; ++round) {
#pragma omp barrier
      const auto t0 = std::chrono::steady_clock::now();
      for (int i = 0; i < kProducts; ++i) c.noalias() = a * b;
#pragma omp barrier
#pragma omp master
      {
        const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rates.push_back(2.0 * kSize * kSize * kSize * kProducts * team / s);
      }
    }
  }
  std::nth_element(rates.begin(), rates.begin() + kRounds / 2, rates.end());
  return rates[kRounds / 2];
}

void to_json(nlohmann::json& j, const EncoderBenchmarkReport& r) {
  nlohmann::json layers = nlohmann::json::array();
  for (const auto& l : r.profile.layers) {
    layers.push_back({{"name", l.name}, {"forward_s", l.forward_s}, {"backward_s", l.backward_s}});
  }
  j = {{"rows", r.rows},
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
       {"share_of_gemm_rate", r.gemm_share}};
}
}  // namespace ruda
