// Where one training of the auto-encoder spends its time: ConvAutoEncoder::train(observations,
// rng, &profile) fills it; without a profile the training reads no clock beyond its own total.
//
// Seconds, summed over the training's epochs. The lanes of a mini-batch run in parallel, so a
// layer's forward_s and backward_s are thread-seconds summed over the lanes: with T busy threads
// they add up to about T x lanes_s. format_profile() shares lanes_s out among the layers in
// proportion to them, so that its rows add up to the training's wall time.
#pragma once

#include <chrono>
#include <string>
#include <vector>

namespace ruda::nn {

// seconds from one lap to the next, for a profile; reads the clock only when on (profiling)
class ProfileClock {
 public:
  explicit ProfileClock(bool on) : on_(on) {
    if (on_) last_ = std::chrono::steady_clock::now();
  }
  double lap() {
    if (!on_) return 0;
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  bool on_;
  std::chrono::steady_clock::time_point last_;
};

struct LayerProfile {
  std::string name;       // e.g. "Conv1d 18->128 k3"
  double forward_s = 0;   // thread-seconds, summed over the lanes and steps
  double backward_s = 0;  // thread-seconds, summed over the lanes and steps
};

struct TrainingProfile {
  std::vector<LayerProfile> layers;  // in the network's order, ReLUs included
  double lane_other_s = 0;      // thread-seconds in the lanes outside the layers: gathering the
                                // rows, the loss and its gradient
  double packing_s = 0;         // wall: the Linear layers' weights packed and the Winograd
                                // layers' transformed, once a step for the lanes' products
  double lanes_s = 0;           // wall: the lanes' forward and backward passes, in parallel
  double batch_gradient_s = 0;  // wall: the Linear layers' weight gradients over the batch
  double gradient_sum_s = 0;    // wall: the lanes' gradients summed in lane order
  double optimiser_s = 0;       // wall: the Adam update
  double validation_s = 0;      // wall: the validation loss after each epoch
  double other_s = 0;           // wall: the rest (scaling, shuffles, keeping the best weights)
  double total_s = 0;           // wall: the whole training, as TrainingReport::seconds
  int epochs = 0;
  long steps = 0;  // mini-batches
  int threads = 0;
  // floating-point operations of the products (Sequential::training_flops and inference_flops
  // times the samples trained and validated): the arithmetic the training cannot do without
  double training_flop = 0, validation_flop = 0;

  // the layers' and lane_other_s's thread-seconds, summed
  double lane_thread_s() const;
  // the products' operations over the training's wall time
  double flops_per_s() const;
};

// a table in milliseconds per epoch: each layer's forward and backward (its share of lanes_s),
// then the other parts and the total
std::string format_profile(const TrainingProfile& profile);

}  // namespace ruda::nn
