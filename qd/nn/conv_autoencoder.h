// The paper's auto-encoder as an encoder: training with Adam and early stopping.
//
// Training (the lab's AURORA settings): features z-scored (std + 1e-3) anew at each training;
// with more than 500 rows, a 75/25 train/validation split drawn anew every epoch, otherwise
// training and validation on all rows; mini-batches of batch_size in a fresh random order every
// epoch; MSE loss; Adam; stop when the validation loss has not improved for `patience` epochs
// (or after max_epochs) and keep the best weights. Weights and Adam's state carry over between
// trainings.
//
// Determinism: a mini-batch is cut into `lanes` fixed slices whose forward and backward passes
// run in parallel, the convolutions' gradients summed over the slices in slice order; the Linear
// layers' weight gradients are products over the whole mini-batch, cut into fixed parts
// (Layer::batch_gradient) run in parallel. Eigen runs single-threaded inside each, so the result
// does not depend on the number of threads.
//
// Speed: the lanes keep their buffers from one step to the next, the Linear layers' weights are
// packed once a step for all the lanes' products (nn/packed_product.h), and the gradient sum and
// Adam run over blocks of parameters in parallel; none of it changes a bit of the results (the
// tests in tests/qd/nn compare them). The Linear layers' gradients over the whole mini-batch
// (their product's depth the 128 samples, not a lane's 16, and no sum over the lanes of their
// 1.6 million weights) add the samples' terms in another order than the lanes did, and the
// 128 -> 128 convolutions compute with Winograd's F(4, 3) (nn/winograd.h), which rounds
// differently from their direct products: README "Speed" measures what each changed.
// train(observations, rng, &profile) says where the time goes.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "qd/encoder.h"
#include "qd/nn/autoencoder_net.h"
#include "qd/nn/training_profile.h"

namespace ruda {

struct AutoEncoderConfig {
  nn::AutoEncoderShape shape;
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double adam_epsilon = 1e-8;
  int batch_size = 128;
  int max_epochs = 50;
  int patience = 3;
  double validation_share = 0.25;
  int split_above = 500;  // rows needed before a validation split is drawn
  int lanes = 8;          // fixed parallel slices of a mini-batch
  int threads = 0;        // 0: OpenMP's default
};

class ConvAutoEncoder : public Encoder {
 public:
  // weights initialised from rng (uniform +-1/sqrt(fan_in))
  ConvAutoEncoder(AutoEncoderConfig config, Rng& rng);

  int latent_dimension() const override { return config_.shape.latent; }
  int input_dimension() const override { return config_.shape.channels * config_.shape.length; }
  TrainingReport train(const RowMatrix& observations, Rng& rng) override {
    return train(observations, rng, nullptr);
  }
  // the same, filling *profile (when given) with where the time went; the results are the same
  TrainingReport train(const RowMatrix& observations, Rng& rng, nn::TrainingProfile* profile);
  // each row's code depends on that row only, bit for bit: not on the other rows, their number
  // or the row's position (every chunk of rows is encoded at the same width, padded with zeros)
  RowMatrix encode(const RowMatrix& observations) const override;
  double reconstruction_loss(const RowMatrix& observations) const override;
  bool encodes_rows_independently() const override { return true; }

  std::size_t parameter_count() const { return params_.size(); }

  // everything training changes: weights, Adam's moments and step, the feature scaling
  struct State {
    Eigen::VectorXf params, adam_m, adam_v;
    long adam_t = 0;
    FeatureScaling scaling;
  };
  State state() const { return {params_, adam_m_, adam_v_, adam_t_, scaling_}; }
  // throws std::invalid_argument when the sizes do not match this network
  void set_state(State s);
  const AutoEncoderConfig& config() const { return config_; }

 private:
  using Mat = nn::Mat<float>;
  using Workspaces = std::vector<nn::Workspace<float>>;

  // x = the (features x width) normalised columns for rows [begin, end) of `rows`, then zero
  // columns up to width (width 0: end - begin)
  static void columns(const RowMatrix& scaled, const std::vector<Eigen::Index>& rows,
                      std::size_t begin, std::size_t end, Eigen::Index width, Mat& x);
  // one Adam step on the rows [begin, end) of order; returns the summed squared error
  double step(const RowMatrix& scaled, const std::vector<Eigen::Index>& order, std::size_t begin,
              std::size_t end, nn::TrainingProfile* profile);
  // the lanes' gradients summed in lane order into lane 0's, element ranges in parallel (those
  // of the layers computing theirs over the batch left out)
  void sum_lane_gradients();
  // the batch-gradient layers' parts, in parallel, into lane 0's gradient
  void batch_gradients();
  // Adam on the summed gradient, element ranges in parallel
  void adam_update();
  // empties the profile and the lanes' timers; adds the lanes' timers and the totals to it
  void start_profile(nn::TrainingProfile& profile);
  void finish_profile(const TrainingReport& report, nn::TrainingProfile& profile) const;
  // mean squared error over the given rows, in parallel chunks, with one workspace per thread
  double loss(const RowMatrix& scaled, const std::vector<Eigen::Index>& rows,
              Workspaces& workspaces) const;

  AutoEncoderConfig config_;
  std::size_t encoder_layers_;  // set by make_autoencoder: declared before net_, initialised first
  nn::Sequential<float> net_;
  Eigen::VectorXf params_, adam_m_, adam_v_;
  long adam_t_ = 0;
  FeatureScaling scaling_;
  int threads_;
  std::vector<Eigen::VectorXf> lane_grads_;
  Workspaces lane_workspaces_;                    // one per lane, kept between steps and trainings
  Workspaces pass_workspaces_;                    // one per thread, for the validation passes
  std::vector<nn::LayerTimes> lane_times_;        // one per lane, when profiling
  std::vector<std::size_t> packing_layers_;       // the layers whose weights are packed for a step
  std::vector<nn::PackedWeights<float>> packed_;  // one per layer, for the packing layers
  // the layers computing their weight gradient over the mini-batch (batch_gradient_parts() > 0),
  // each (layer, part) of them, and per layer the mini-batch's inputs and dL/dy the lanes fill
  std::vector<std::size_t> batch_gradient_layers_;
  std::vector<std::pair<std::size_t, Eigen::Index>> batch_gradient_parts_;
  std::vector<Mat> batch_x_, batch_dy_;
  std::vector<nn::GemmBuffers<float>> thread_buffers_;  // one per thread, for those products
  // the element ranges of the lane gradients' sum: the other layers', in blocks
  std::vector<std::pair<Eigen::Index, Eigen::Index>> summed_blocks_;
};

}  // namespace ruda
