// The paper's auto-encoder as an encoder: training with Adam and early stopping.
//
// Training, by default as the lab's AURORA code does it (cpp/modifier/network_loader_pytorch.hpp,
// `training`, with cpp/environments/hexapod/params_hexapod.hpp's batch_size 20000 and
// nb_epochs 10000): features z-scored (std + 1e-3) anew at each training; Adam created anew at
// each training (reset_optimiser); every epoch, at most max_rows rows drawn at random and, above
// split_above rows, floor(75 %) of them trained on and the rest validated on (otherwise both on
// all of them); the training rows in one batch (batch_size 20000: one Adam step an epoch) on the
// MSE loss; after the epoch, the validation error (the mean over rows of each row's error's
// Euclidean norm, as the lab's eval) enters a window of `window` epochs, and training stops when
// the window is full, the window's mean is above its oldest entry (the error has risen) and the
// training rows' error is below the one the training started from; the last weights are kept.
// The lab checks after every batch; ruda after every epoch, the same when an epoch is one batch.
//
// EarlyStopping::kPatience, the common deep-learning rule: mini-batches of batch_size in a fresh
// random order every epoch, the split's validation share rounded, stop when the validation MSE
// has not improved for `patience` epochs (or after max_epochs) and keep the best weights; with
// batch_size 128, max_epochs 50 and reset_optimiser false it is the training REPRODUCTION.md's
// grid ran with (CHANGELOG.md, 2026-12-17). Weights carry over between trainings in both.
//
// Determinism: a mini-batch is cut into `lanes` fixed slices whose forward and backward passes
// run in parallel, the convolutions' gradients summed over the slices in slice order (a batch of
// more than chunk_rows rows: first into ceil(rows / chunk_rows) chunks of equal sizes, give or
// take a row, each cut into `lanes` slices, each lane adding its slices' gradients in chunk
// order, so that its buffers stay a few samples wide instead of a whole batch's thousands, which
// ran an epoch at half the speed); the Linear layers' weight gradients are products over each
// chunk's samples, cut into fixed parts (Layer::batch_gradient) run in parallel, the chunks'
// added in chunk order. Eigen runs single-threaded inside each, so the result does not depend
// on the number of threads.
//
// Speed: the lanes keep their buffers from one step to the next, the Linear layers' weights are
// packed once a step for all the lanes' products (nn/packed_product.h), and the gradient sum and
// Adam run over blocks of parameters in parallel; none of it changes a bit of the results (the
// tests in tests/qd/nn compare them). The Linear layers' gradients over a chunk (their
// product's depth the chunk's samples, not a lane's, and no sum over the lanes of their 1.6
// million weights) add the samples' terms in another order than the lanes did, and the
// 128 -> 128 convolutions compute with Winograd's F(4, 3) (nn/winograd.h), which rounds
// differently from their direct products: CHANGELOG.md measures what each changed.
// train(observations, rng, &profile) says where the time goes.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "qd/encoder.h"
#include "qd/nn/autoencoder_net.h"
#include "qd/nn/training_profile.h"

namespace ruda {

// when training stops (see above)
enum class EarlyStopping {
  kRisingWindow,  // the lab's: the validation error's window has risen
  kPatience,      // `patience` epochs without a better validation MSE
};

struct AutoEncoderConfig {
  nn::AutoEncoderShape shape;
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double adam_epsilon = 1e-8;
  int batch_size = 20000;  // the lab's: the training rows in one batch
  int max_epochs = 10000;  // the lab's nb_epochs
  EarlyStopping stopping = EarlyStopping::kRisingWindow;
  int window = 5;               // kRisingWindow: epochs in the window (the lab's size_previous_avg)
  int patience = 3;             // kPatience: epochs without improvement
  bool reset_optimiser = true;  // Adam's moments and step zeroed at each training (the lab)
  int max_rows = 10000;         // rows drawn each epoch at most (the lab's 10000)
  double validation_share = 0.25;
  int split_above = 500;  // rows needed before a validation split is drawn
  int lanes = 8;          // fixed parallel slices of a mini-batch
  int chunk_rows = 256;   // a larger batch runs through the lanes in chunks of at most this many
  int threads = 0;        // 0: OpenMP's default
};

// kRisingWindow's test after epoch `epoch` (0-based), `ring` holding the last ring.size()
// validation errors, epoch e's at e % ring.size(): the ring is full and its mean is above its
// oldest entry, the one at (epoch + 1) % ring.size()
bool validation_error_has_risen(const std::vector<double>& ring, int epoch);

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
  // parameters per parallel block of the gradient sum and the update: a block of each of the
  // lanes' gradients and Adam's vectors stays in cache
  static constexpr Eigen::Index kUpdateBlock = 16384;

  // x = the (features x width) normalised columns for rows [begin, end) of `rows`, then zero
  // columns up to width (width 0: end - begin)
  static void columns(const RowMatrix& scaled, const std::vector<Eigen::Index>& rows,
                      std::size_t begin, std::size_t end, Eigen::Index width, Mat& x);
  // one Adam step on the rows [begin, end) of order; returns the summed squared error
  double step(const RowMatrix& scaled, const std::vector<Eigen::Index>& order, std::size_t begin,
              std::size_t end, nn::TrainingProfile* profile);
  // the lanes' workspaces pointed at this object's packed weights and the Linear layers' chunk
  // buffers, those `widest` columns wide (conv_autoencoder_step.cc)
  void prepare_lanes(std::size_t widest);
  // a lane's slice [lo, hi) of the chunk starting at row `from` of the batch at `begin`:
  // forward, loss, backward into the lane's gradient (set by the first chunk, added to by the
  // others); returns the slice's squared error
  double lane_slice(const RowMatrix& scaled, const std::vector<Eigen::Index>& order,
                    std::size_t begin, std::size_t from, std::size_t lo, std::size_t hi, int lane,
                    bool first_chunk, float grad_scale, nn::LayerTimes* times);
  // the lanes' gradients summed in lane order into lane 0's, element ranges in parallel (those
  // of the layers computing theirs over the batch left out)
  void sum_lane_gradients();
  // Adam on the summed gradient, element ranges in parallel
  void adam_update();
  // empties the profile and the lanes' timers; adds the lanes' timers and the totals to it
  void start_profile(nn::TrainingProfile& profile);
  void finish_profile(const TrainingReport& report, nn::TrainingProfile& profile) const;
  // the reconstruction's errors over the given rows, in parallel chunks, one workspace a thread
  struct Errors {
    double mean_squared = 0;   // over rows and features: the loss trained on
    double mean_row_norm = 0;  // over rows, each row's error's Euclidean norm: the lab's eval
  };
  Errors errors(const RowMatrix& scaled, const std::vector<Eigen::Index>& rows,
                Workspaces& workspaces) const;
  // one epoch's Adam steps over `order` in batches of batch_size; returns the summed squared error
  double train_epoch(const RowMatrix& scaled, const std::vector<Eigen::Index>& order,
                     nn::TrainingProfile* profile);
  // the validation errors, timed and counted in the profile
  Errors validate(const RowMatrix& scaled, const std::vector<Eigen::Index>& rows,
                  nn::TrainingProfile* profile);
  // the two stopping rules' epochs (see the top of this file), filling the report
  void train_until_error_rises(const RowMatrix& scaled, Rng& rng, nn::TrainingProfile* profile,
                               TrainingReport& report);
  void train_with_patience(const RowMatrix& scaled, Rng& rng, nn::TrainingProfile* profile,
                           TrainingReport& report);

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
