// The paper's convolutional auto-encoder as a sequence of layers over one flat parameter vector.
//
//   encoder: Conv1d(C -> F, k) ReLU, Conv1d(F -> F, k) ReLU, Linear(F (L - 2k + 2) -> H) ReLU,
//            Linear(H -> Z)
//   decoder: Linear(Z -> H) ReLU, Linear(H -> F (L - 3k + 3)) ReLU, ConvTranspose1d(F -> F, k)
//            ReLU, ConvTranspose1d(F -> F, k) ReLU, ConvTranspose1d(F -> C, k)
// with C = 18 streams, L = 30 samples, F = 128 filters, k = 3, H = 256, Z = 10 for the hexapod.
#pragma once

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

#include "qd/nn/conv_layers.h"
#include "qd/rng.h"

namespace ruda::nn {

struct AutoEncoderShape {
  int channels = 18;
  int length = 30;
  int filters = 128;
  int kernel = 3;
  int hidden = 256;
  int latent = 10;
};

// activations of one forward pass: acts[0] is the input, acts[i + 1] layer i's output; the
// layers' scratch; the gradient flowing back. Kept from one step to the next, so that a step
// allocates nothing once the buffers have their sizes
template <typename S>
struct Workspace {
  std::vector<Mat<S>> acts;
  std::vector<LayerScratch<S>> scratch;
  Mat<S> grad, next_grad;
  GemmBuffers<S> buffers;  // the layers' products' packing buffers
};

// seconds each layer spent in its forward and backward passes, and other_s the caller's own,
// added to when profiling
struct LayerTimes {
  std::vector<double> forward_s, backward_s;
  double other_s = 0;
};

template <typename S>
class Sequential {
 public:
  void add(std::unique_ptr<Layer<S>> layer) {
    offsets_.push_back(parameter_count_);
    parameter_count_ += layer->parameter_count();
    layers_.push_back(std::move(layer));
  }
  std::size_t parameter_count() const { return parameter_count_; }
  std::size_t size() const { return layers_.size(); }
  const Layer<S>& layer(std::size_t i) const { return *layers_[i]; }
  std::size_t offset(std::size_t i) const { return offsets_[i]; }

  // gives ws one activation per layer boundary and one scratch per layer, the scratch pointing
  // at ws's product buffers
  void prepare(Workspace<S>& ws) const {
    ws.acts.resize(layers_.size() + 1);
    ws.scratch.resize(layers_.size());
    for (LayerScratch<S>& s : ws.scratch) s.buffers = &ws.buffers;
  }

  // runs layers [first, last) on x; ws.acts[first] = x ... ws.acts[last] = the output
  void forward(const S* params, const Mat<S>& x, Workspace<S>& ws, std::size_t first = 0,
               std::size_t last = ~std::size_t{0}) const {
    prepare(ws);
    ws.acts[first] = x;
    run_forward(params, ws, first, last);
  }
  // the same on the input already in ws.acts[first] (ws prepared, and not copied or moved
  // since); times, when given, gets each layer's seconds added
  void run_forward(const S* params, Workspace<S>& ws, std::size_t first, std::size_t last,
                   LayerTimes* times = nullptr) const {
    last = std::min(last, layers_.size());
    for (std::size_t i = first; i < last; ++i) {
      timed(times ? &times->forward_s[i] : nullptr, [&] {
        layers_[i]->forward(params + offsets_[i], ws.acts[i], ws.acts[i + 1], ws.scratch[i]);
      });
    }
  }

  // back-propagates dL/d(output) through every layer after a full forward pass; adds the
  // parameter gradients to grads
  void backward(const S* params, const Mat<S>& doutput, Workspace<S>& ws, S* grads) const {
    ws.grad = doutput;
    run_backward(params, ws, grads);
  }
  // the same with dL/d(output) already in ws.grad. zero_grads: sets the gradients instead, each
  // layer's slice zeroed just before the layer writes it (while it is about to be in cache). A
  // layer whose scratch has batch_dy leaves its slice as it is (its batch_gradient fills it)
  void run_backward(const S* params, Workspace<S>& ws, S* grads, bool zero_grads = false,
                    LayerTimes* times = nullptr) const {
    for (std::size_t i = layers_.size(); i-- > 0;) {
      timed(times ? &times->backward_s[i] : nullptr, [&] {
        S* g = grads + offsets_[i];
        if (zero_grads && !ws.scratch[i].batch_dy) {
          std::fill(g, g + layers_[i]->parameter_count(), S(0));
        }
        layers_[i]->backward(params + offsets_[i], ws.acts[i], ws.acts[i + 1], ws.grad, g,
                             i > 0 ? &ws.next_grad : nullptr, ws.scratch[i]);
      });
      if (i > 0) std::swap(ws.grad, ws.next_grad);
    }
  }

  // floating-point operations of the products, per sample: a forward pass (inference), or a
  // forward and a backward pass (training: weight gradients everywhere, input gradients for
  // every layer but the first, as run_backward computes them)
  double inference_flops() const {
    double macs = 0;
    for (const auto& l : layers_) macs += l->multiply_adds();
    return 2 * macs;
  }
  double training_flops() const {
    if (layers_.empty()) return 0;
    return 3 * inference_flops() - 2 * layers_.front()->multiply_adds();
  }

  // PyTorch's default: weights and biases uniform in +-1/sqrt(fan_in)
  void initialise(S* params, Rng& rng) const {
    for (std::size_t i = 0; i < layers_.size(); ++i) {
      const auto fan_in = layers_[i]->fan_in();
      if (fan_in == 0) continue;
      const double bound = 1.0 / std::sqrt(static_cast<double>(fan_in));
      for (std::size_t j = 0; j < layers_[i]->parameter_count(); ++j)
        params[offsets_[i] + j] = static_cast<S>(rng.uniform(-bound, bound));
    }
  }

 private:
  template <typename F>
  static void timed(double* seconds, F&& f) {
    if (!seconds) return f();
    const auto t0 = std::chrono::steady_clock::now();
    f();
    *seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  std::vector<std::unique_ptr<Layer<S>>> layers_;
  std::vector<std::size_t> offsets_;
  std::size_t parameter_count_ = 0;
};

// the auto-encoder; *encoder_layers is set to the number of layers up to the latent
template <typename S>
Sequential<S> make_autoencoder(const AutoEncoderShape& s, std::size_t* encoder_layers) {
  Sequential<S> net;
  const int l1 = s.length - s.kernel + 1, l2 = l1 - s.kernel + 1;
  net.add(std::make_unique<Conv1d<S>>(s.channels, s.filters, s.kernel, s.length));
  net.add(std::make_unique<Relu<S>>(s.filters * l1));
  net.add(std::make_unique<Conv1d<S>>(s.filters, s.filters, s.kernel, l1));
  net.add(std::make_unique<Relu<S>>(s.filters * l2));
  net.add(std::make_unique<Linear<S>>(s.filters * l2, s.hidden));
  net.add(std::make_unique<Relu<S>>(s.hidden));
  net.add(std::make_unique<Linear<S>>(s.hidden, s.latent));
  *encoder_layers = net.size();
  // the decoder grows the length by k - 1 per transposed convolution: three of them
  const int d0 = s.length - 3 * (s.kernel - 1), d1 = d0 + s.kernel - 1, d2 = d1 + s.kernel - 1;
  net.add(std::make_unique<Linear<S>>(s.latent, s.hidden));
  net.add(std::make_unique<Relu<S>>(s.hidden));
  net.add(std::make_unique<Linear<S>>(s.hidden, s.filters * d0));
  net.add(std::make_unique<Relu<S>>(s.filters * d0));
  net.add(std::make_unique<ConvTranspose1d<S>>(s.filters, s.filters, s.kernel, d0));
  net.add(std::make_unique<Relu<S>>(s.filters * d1));
  net.add(std::make_unique<ConvTranspose1d<S>>(s.filters, s.filters, s.kernel, d1));
  net.add(std::make_unique<Relu<S>>(s.filters * d2));
  net.add(std::make_unique<ConvTranspose1d<S>>(s.filters, s.channels, s.kernel, d2));
  return net;
}

}  // namespace ruda::nn
