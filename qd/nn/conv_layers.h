// The auto-encoder's convolutions (Conv1d, ConvTranspose1d): matrix products on unrolled
// inputs, or, for kernels of 3 between wide layers (the paper's 128 -> 128 ones), Winograd's
// F(4, 3) (winograd.h: about half the multiply-adds, another rounding); the unrolling and the
// reshaping around the products copy contiguous runs or transpose in registers, into the
// LayerScratch buffers (nn_layers.h).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "qd/nn/nn_layers.h"
#include "qd/nn/packed_product.h"
#include "qd/nn/transpose.h"
#include "qd/nn/winograd.h"

namespace ruda::nn {

// how a convolution computes: automatic picks Winograd's F(4, 3) (winograd.h) for kernels of 3
// between layers of at least kWinogradChannels channels, where its products are wide enough to
// gain (the paper's 128 -> 128 layers), and the direct product elsewhere
enum class ConvAlgorithm { automatic, direct, winograd };
inline constexpr Eigen::Index kWinogradChannels = 32;

inline bool uses_winograd(ConvAlgorithm a, Eigen::Index c_in, Eigen::Index c_out, Eigen::Index k) {
  if (a == ConvAlgorithm::winograd && k != winograd::kTaps) {
    throw std::invalid_argument("Winograd's F(4, 3) needs a kernel of 3, not " + std::to_string(k));
  }
  return a == ConvAlgorithm::winograd || (a == ConvAlgorithm::automatic && k == winograd::kTaps &&
                                          std::min(c_in, c_out) >= kWinogradChannels);
}

// the transformed weights a Winograd layer's passes use: those packed once a step for the lanes
// when given, else transformed into scratch u by every forward pass (where backward finds them)
template <typename S>
const S* winograd_weights(const winograd::Correlation& c, const S* p, LayerScratch<S>& s) {
  if (s.packed && s.packed->transformed.size() > 0) return s.packed->transformed.data();
  winograd::transform_weights(c, p, s.u);
  return s.u.data();
}
template <typename S>
const S* winograd_weights_used(const LayerScratch<S>& s) {
  return s.packed && s.packed->transformed.size() > 0 ? s.packed->transformed.data() : s.u.data();
}

// a convolution's bias gradient: each channel's dL/dy summed over its steps, sample by sample
template <typename S>
void add_bias_gradient(const Mat<S>& dy, S* gb, Eigen::Index channels, Eigen::Index length) {
  for (Eigen::Index n = 0; n < dy.cols(); ++n)
    for (Eigen::Index o = 0; o < channels; ++o)
      gb[o] += dy.col(n).segment(o * length, length).sum();
}

// 1-D convolution, stride 1, no padding: (c_in x length) -> (c_out x length - k + 1);
// W (c_out x c_in * k) with W(o, i * k + j) the weight of input channel i at offset j.
// As a product: z = W patches, patches (c_in k x l_out batch) with column b l_out + t the
// inputs sample b's output at time t sees. Scratch a keeps patches transposed (each of its
// columns is then a run of an input channel, copied whole), b the product, c dL/dpatches, t a
// sample's block of it transposed. With Winograd's F(4, 3): a keeps the transformed input, b
// the products, c their dL/dV, t a sample's steps (winograd.h)
template <typename S>
class Conv1d : public Layer<S> {
 public:
  Conv1d(Eigen::Index c_in, Eigen::Index c_out, Eigen::Index k, Eigen::Index length,
         ConvAlgorithm algorithm = ConvAlgorithm::automatic)
      : c_in_(c_in),
        c_out_(c_out),
        k_(k),
        l_in_(length),
        l_out_(length - k + 1),
        winograd_(uses_winograd(algorithm, c_in, c_out, k)),
        // K(o, i, j) = W(o, i k + j)
        correlation_{c_in, c_out, l_in_, l_out_, 0, {1, k * c_out, c_out, 0}} {}
  std::string name() const override {
    return "Conv1d " + std::to_string(c_in_) + "->" + std::to_string(c_out_) + " k" +
           std::to_string(k_) + (winograd_ ? " F(4,3)" : "");
  }
  std::size_t parameter_count() const override { return c_out_ * c_in_ * k_ + c_out_; }
  Eigen::Index input_size() const override { return c_in_ * l_in_; }
  Eigen::Index output_size() const override { return c_out_ * l_out_; }
  Eigen::Index fan_in() const override { return c_in_ * k_; }
  double multiply_adds() const override {
    if (winograd_) return correlation_.multiply_adds();
    return static_cast<double>(c_out_) * c_in_ * k_ * l_out_;
  }
  bool packs_weights() const override { return winograd_; }
  void pack_weights(const S* p, Eigen::Index, PackedWeights<S>& packed) const override {
    if (winograd_) winograd::transform_weights(correlation_, p, packed.transformed);
  }

 private:
  void do_forward(const S* p, const Mat<S>& x, Mat<S>& y, LayerScratch<S>& s) const override {
    if (winograd_) {
      winograd::forward(correlation_, winograd_weights(correlation_, p, s), bias(p), x, y, s.a, s.b,
                        s.t, s.buffers);
      return;
    }
    const Eigen::Index batch = x.cols();
    unroll(x, s.a);
    s.b.resize(c_out_, l_out_ * batch);
    product(s.buffers, weights(p), s.a.transpose(), s.b, false);  // z
    // z + bias, (c_out x l_out) per sample -> (c_out l_out) per sample
    y.resize(output_size(), batch);
    for (Eigen::Index n = 0; n < batch; ++n) {
      detail::transpose(s.b.data() + n * l_out_ * c_out_, c_out_, c_out_, l_out_, y.col(n).data(),
                        l_out_, p + c_out_ * c_in_ * k_);
    }
  }

  void do_backward(const S* p, const Mat<S>& x, const Mat<S>&, const Mat<S>& dy, S* g, Mat<S>* dx,
                   LayerScratch<S>& s) const override {
    const Eigen::Index batch = x.cols();
    if (winograd_) {
      winograd::backward(correlation_, winograd_weights_used(s), s.a, dy, g, dx, s.b, s.c, s.du,
                         s.t, s.buffers);
      add_bias_gradient(dy, g + c_out_ * c_in_ * k_, c_out_, l_out_);
      return;
    }
    // dz (c_out x l_out batch) in scratch b, which held z
    Mat<S>& dz = s.b;
    dz.resize(c_out_, l_out_ * batch);
    for (Eigen::Index n = 0; n < batch; ++n) {
      detail::transpose(dy.col(n).data(), l_out_, l_out_, c_out_, dz.data() + n * l_out_ * c_out_,
                        c_out_);
    }
    Eigen::Map<Mat<S>> gw(g, c_out_, c_in_ * k_);
    Eigen::Map<Eigen::Matrix<S, Eigen::Dynamic, 1>> gb(g + c_out_ * c_in_ * k_, c_out_);
    product(s.buffers, dz, s.a, gw, true);
    gb += dz.rowwise().sum();
    if (!dx) return;
    Mat<S>& dpatches = s.c;
    dpatches.resize(c_in_ * k_, l_out_ * batch);
    product(s.buffers, weights(p).transpose(), dz, dpatches, false);
    // col2im: each input gets its k terms in offset order j = 0, 1, ...
    const Eigen::Index rows = c_in_ * k_;
    s.t.resize(l_out_, rows);
    dx->setZero(input_size(), batch);
    for (Eigen::Index n = 0; n < batch; ++n) {
      detail::transpose(dpatches.data() + n * l_out_ * rows, rows, rows, l_out_, s.t.data(),
                        l_out_);
      auto out = dx->col(n);
      for (Eigen::Index i = 0; i < c_in_; ++i)
        for (Eigen::Index j = 0; j < k_; ++j)
          out.segment(i * l_in_ + j, l_out_) += s.t.col(i * k_ + j);
    }
  }

  // patches transposed (l_out batch x c_in k): column i k + j is channel i shifted by j
  void unroll(const Mat<S>& x, Mat<S>& patches_t) const {
    const Eigen::Index batch = x.cols();
    patches_t.resize(l_out_ * batch, c_in_ * k_);
    for (Eigen::Index i = 0; i < c_in_; ++i)
      for (Eigen::Index j = 0; j < k_; ++j)
        for (Eigen::Index n = 0; n < batch; ++n)
          patches_t.col(i * k_ + j).segment(n * l_out_, l_out_) =
              x.col(n).segment(i * l_in_ + j, l_out_);
  }
  Eigen::Map<const Mat<S>> weights(const S* p) const { return {p, c_out_, c_in_ * k_}; }
  const S* bias(const S* p) const { return p + c_out_ * c_in_ * k_; }
  Eigen::Index c_in_, c_out_, k_, l_in_, l_out_;
  bool winograd_;
  winograd::Correlation correlation_;
};

// 1-D transposed convolution, stride 1, no padding: (c_in x length) -> (c_out x length + k - 1);
// W (c_out * k x c_in) with W(o * k + j, i) the weight from input channel i to output channel o
// at offset j: y(o, t + j) += W(o * k + j, i) x(i, t). As a product: cols = W xr, xr
// (c_in x l_in batch) the input by channel. Scratch a keeps xr transposed (each column a
// channel, copied whole), b the product, c dL/dxr, t a sample's block transposed. With
// Winograd's F(4, 3), the correlation of x padded by k - 1 with the kernel flipped, scratch as
// for Conv1d
template <typename S>
class ConvTranspose1d : public Layer<S> {
 public:
  ConvTranspose1d(Eigen::Index c_in, Eigen::Index c_out, Eigen::Index k, Eigen::Index length,
                  ConvAlgorithm algorithm = ConvAlgorithm::automatic)
      : c_in_(c_in),
        c_out_(c_out),
        k_(k),
        l_in_(length),
        l_out_(length + k - 1),
        winograd_(uses_winograd(algorithm, c_in, c_out, k)),
        // y(o, s) = sum_i sum_j' W(o k + k - 1 - j', i) x(i, s + j' - (k - 1)): a correlation
        // with the kernel flipped, K(o, i, j') = W(o k + k - 1 - j', i)
        correlation_{c_in, c_out, l_in_, l_out_, k - 1, {k, k * c_out, -1, k - 1}} {}
  std::string name() const override {
    return "ConvTranspose1d " + std::to_string(c_in_) + "->" + std::to_string(c_out_) + " k" +
           std::to_string(k_) + (winograd_ ? " F(4,3)" : "");
  }
  std::size_t parameter_count() const override { return c_out_ * k_ * c_in_ + c_out_; }
  Eigen::Index input_size() const override { return c_in_ * l_in_; }
  Eigen::Index output_size() const override { return c_out_ * l_out_; }
  Eigen::Index fan_in() const override { return c_in_ * k_; }
  double multiply_adds() const override {
    if (winograd_) return correlation_.multiply_adds();
    return static_cast<double>(c_out_) * k_ * c_in_ * l_in_;
  }
  bool packs_weights() const override { return winograd_; }
  void pack_weights(const S* p, Eigen::Index, PackedWeights<S>& packed) const override {
    if (winograd_) winograd::transform_weights(correlation_, p, packed.transformed);
  }

 private:
  void do_forward(const S* p, const Mat<S>& x, Mat<S>& y, LayerScratch<S>& s) const override {
    if (winograd_) {
      winograd::forward(correlation_, winograd_weights(correlation_, p, s), p + c_out_ * k_ * c_in_,
                        x, y, s.a, s.b, s.t, s.buffers);
      return;
    }
    const Eigen::Index batch = x.cols(), rows = c_out_ * k_;
    by_channel(x, s.a);
    s.b.resize(rows, l_in_ * batch);
    product(s.buffers, weights(p), s.a.transpose(), s.b, false);  // (c_out k x l_in batch)
    // each output: the bias, then its k terms in offset order j = 0, 1, ...
    const S* b = p + c_out_ * k_ * c_in_;
    s.t.resize(l_in_, rows);
    y.resize(output_size(), batch);
    for (Eigen::Index n = 0; n < batch; ++n) {
      detail::transpose(s.b.data() + n * l_in_ * rows, rows, rows, l_in_, s.t.data(), l_in_);
      auto out = y.col(n);
      for (Eigen::Index o = 0; o < c_out_; ++o) {
        out.segment(o * l_out_, l_out_).setConstant(b[o]);
        for (Eigen::Index j = 0; j < k_; ++j)
          out.segment(o * l_out_ + j, l_in_) += s.t.col(o * k_ + j);
      }
    }
  }

  void do_backward(const S* p, const Mat<S>& x, const Mat<S>&, const Mat<S>& dy, S* g, Mat<S>* dx,
                   LayerScratch<S>& s) const override {
    const Eigen::Index batch = x.cols(), rows = c_out_ * k_;
    add_bias_gradient(dy, g + c_out_ * k_ * c_in_, c_out_, l_out_);
    if (winograd_) {
      winograd::backward(correlation_, winograd_weights_used(s), s.a, dy, g, dx, s.b, s.c, s.du,
                         s.t, s.buffers);
      return;
    }
    // dcols (c_out k x l_in batch) in scratch b, which held the product: per sample, the runs
    // of dy each weight row sees, then transposed
    Mat<S>& dcols = s.b;
    dcols.resize(rows, l_in_ * batch);
    s.t.resize(l_in_, rows);
    for (Eigen::Index n = 0; n < batch; ++n) {
      for (Eigen::Index o = 0; o < c_out_; ++o)
        for (Eigen::Index j = 0; j < k_; ++j)
          s.t.col(o * k_ + j) = dy.col(n).segment(o * l_out_ + j, l_in_);
      detail::transpose(s.t.data(), l_in_, l_in_, rows, dcols.data() + n * l_in_ * rows, rows);
    }
    Eigen::Map<Mat<S>> gw(g, c_out_ * k_, c_in_);
    product(s.buffers, dcols, s.a, gw, true);
    if (!dx) return;
    Mat<S>& dxr = s.c;
    dxr.resize(c_in_, l_in_ * batch);
    product(s.buffers, weights(p).transpose(), dcols, dxr, false);  // (c_in x l_in batch)
    dx->resize(input_size(), batch);
    for (Eigen::Index n = 0; n < batch; ++n) {
      detail::transpose(dxr.data() + n * l_in_ * c_in_, c_in_, c_in_, l_in_, dx->col(n).data(),
                        l_in_);
    }
  }

  // xr transposed (l_in batch x c_in): column i is channel i
  void by_channel(const Mat<S>& x, Mat<S>& xr_t) const {
    const Eigen::Index batch = x.cols();
    xr_t.resize(l_in_ * batch, c_in_);
    for (Eigen::Index i = 0; i < c_in_; ++i)
      for (Eigen::Index n = 0; n < batch; ++n)
        xr_t.col(i).segment(n * l_in_, l_in_) = x.col(n).segment(i * l_in_, l_in_);
  }
  Eigen::Map<const Mat<S>> weights(const S* p) const { return {p, c_out_ * k_, c_in_}; }
  Eigen::Index c_in_, c_out_, k_, l_in_, l_out_;
  bool winograd_;
  winograd::Correlation correlation_;
};

}  // namespace ruda::nn
