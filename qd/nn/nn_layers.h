// Layers of the auto-encoder, written with Eigen, each with a forward and a backward pass: the
// base (Layer, LayerScratch), Linear and Relu.
//
// A batch is a matrix with one column per sample (features x batch). Convolutional layers read
// and write their features channel-major: feature c * length + t is channel c at time t, which
// is how the observation streams are laid out, so flattening costs nothing. Parameters live in
// one flat vector owned by the network; a layer sees its slice (weights first, then biases).
// Templated on the scalar: float for training, double for the gradient checks in tests.
// The convolutions are in conv_layers.h. Buffers live in a LayerScratch the caller keeps, so a
// training step allocates nothing; the products are Eigen's, bit for bit, whether through Eigen
// or through product() and PackedLhs (packed_product.h), and every sum of several terms into
// one element adds them in the same order with or without these buffers (the tests compare both
// ways, bit for bit).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "qd/nn/packed_product.h"
#include "qd/nn/transpose.h"
#include "qd/nn/winograd.h"

namespace ruda::nn {

// buffers a layer fills in its forward pass and reads in its backward pass (the unrolled input
// of a convolution; a Winograd convolution's transformed weights u when none are packed, and
// du their gradient), and reuses from one call to the next. When set: buffers, the matrix
// products' packing buffers (shared by the layers of a pass); packed, the layer's weights packed
// for the current parameters (shared by the lanes of a step); batch_x and batch_dy, for a layer
// with batch_gradient_parts() > 0, the mini-batch's inputs and dL/dy, into which its backward
// pass copies its own at column batch_column instead of computing dL/dparams (batch_gradient
// does, once for the whole mini-batch)
template <typename S>
struct LayerScratch {
  Mat<S> a, b, c, t, u, du;
  GemmBuffers<S>* buffers = nullptr;
  const PackedWeights<S>* packed = nullptr;
  Mat<S>*batch_x = nullptr, *batch_dy = nullptr;
  Eigen::Index batch_column = 0;
};

template <typename S>
class Layer {
 public:
  virtual ~Layer() = default;
  virtual std::string name() const = 0;
  virtual std::size_t parameter_count() const { return 0; }
  virtual Eigen::Index input_size() const = 0;
  virtual Eigen::Index output_size() const = 0;
  // fan-in for initialisation (0: no parameters)
  virtual Eigen::Index fan_in() const { return 0; }
  // the multiply-adds of the forward pass's product, per sample (0: no product); the backward
  // pass's weight and input gradients are products of the same size each
  virtual double multiply_adds() const { return 0; }
  // whether pack_weights does anything: it packs the weights for products with cols columns,
  // so that passes given them in their scratch skip packing the weights themselves
  virtual bool packs_weights() const { return false; }
  virtual void pack_weights(const S* /*params*/, Eigen::Index /*cols*/,
                            PackedWeights<S>& /*packed*/) const {}
  // layers whose dL/dparams can be computed apart from the backward pass, over many samples at
  // once: the number of independent parts it is cut into (0: it cannot), and part `part` of
  // dL/dparams from the first `cols` columns of the samples' inputs x and dL/dy, set, or added
  // to grads when add. Each part is one product of the same shape whatever the number of
  // threads running the parts
  virtual Eigen::Index batch_gradient_parts() const { return 0; }
  virtual void batch_gradient(const Mat<S>& /*x*/, const Mat<S>& /*dy*/, Eigen::Index /*cols*/,
                              Eigen::Index /*part*/, S* /*grads*/, GemmBuffers<S>* /*buffers*/,
                              bool /*add*/) const {}

  // y = f(x; params), keeping in scratch what the backward pass needs
  void forward(const S* params, const Mat<S>& x, Mat<S>& y, LayerScratch<S>& scratch) const {
    do_forward(params, x, y, scratch);
  }
  void forward(const S* params, const Mat<S>& x, Mat<S>& y) const {
    LayerScratch<S> scratch;
    do_forward(params, x, y, scratch);
  }
  // given x, y = f(x), dL/dy and the scratch of forward(x): adds dL/dparams to grads and, when
  // dx is given (not dy), sets dL/dx. The scratch may be overwritten
  void backward(const S* params, const Mat<S>& x, const Mat<S>& y, const Mat<S>& dy, S* grads,
                Mat<S>* dx, LayerScratch<S>& scratch) const {
    do_backward(params, x, y, dy, grads, dx, scratch);
  }
  // the same without the forward pass's scratch: recomputes it
  void backward(const S* params, const Mat<S>& x, const Mat<S>& y, const Mat<S>& dy, S* grads,
                Mat<S>* dx) const {
    LayerScratch<S> scratch;
    Mat<S> again;
    do_forward(params, x, again, scratch);
    do_backward(params, x, y, dy, grads, dx, scratch);
  }

 private:
  virtual void do_forward(const S* params, const Mat<S>& x, Mat<S>& y,
                          LayerScratch<S>& scratch) const = 0;
  virtual void do_backward(const S* params, const Mat<S>& x, const Mat<S>& y, const Mat<S>& dy,
                           S* grads, Mat<S>* dx, LayerScratch<S>& scratch) const = 0;
};

// y = W x + b, W (out x in)
template <typename S>
class Linear : public Layer<S> {
 public:
  Linear(Eigen::Index in, Eigen::Index out) : in_(in), out_(out) {}
  std::string name() const override {
    return "Linear " + std::to_string(in_) + "->" + std::to_string(out_);
  }
  std::size_t parameter_count() const override { return in_ * out_ + out_; }
  Eigen::Index input_size() const override { return in_; }
  Eigen::Index output_size() const override { return out_; }
  Eigen::Index fan_in() const override { return in_; }
  double multiply_adds() const override { return static_cast<double>(in_) * out_; }
  bool packs_weights() const override { return true; }
  void pack_weights(const S* p, Eigen::Index cols, PackedWeights<S>& packed) const override {
    packed.forward.pack(p, out_, in_, out_, cols);
    packed.backward.pack(p, in_, out_, out_, cols);
  }
  // dW = dy x^T over the mini-batch (depth: its samples), cut along W's longer side into parts
  // of kGradientPart rows or columns; the bias's gradient with part 0
  Eigen::Index batch_gradient_parts() const override {
    return (std::max(in_, out_) + kGradientPart - 1) / kGradientPart;
  }
  void batch_gradient(const Mat<S>& x_all, const Mat<S>& dy_all, Eigen::Index samples,
                      Eigen::Index part, S* g, GemmBuffers<S>* buffers, bool add) const override {
    const auto x = x_all.leftCols(samples);
    const auto dy = dy_all.leftCols(samples);
    Eigen::Map<Mat<S>> gw(g, out_, in_);
    const Eigen::Index first = part * kGradientPart;
    if (in_ >= out_) {
      const Eigen::Index cols = std::min(kGradientPart, in_ - first);
      product(buffers, dy, x.middleRows(first, cols).transpose(), gw.middleCols(first, cols), add);
    } else {
      const Eigen::Index rows = std::min(kGradientPart, out_ - first);
      product(buffers, dy.middleRows(first, rows), x.transpose(), gw.middleRows(first, rows), add);
    }
    if (part == 0) {
      Eigen::Map<Eigen::Matrix<S, Eigen::Dynamic, 1>> gb(g + in_ * out_, out_);
      if (add) {
        gb += dy.rowwise().sum();
      } else {
        gb = dy.rowwise().sum();
      }
    }
  }

 private:
  void do_forward(const S* p, const Mat<S>& x, Mat<S>& y, LayerScratch<S>& s) const override {
    y.resize(out_, x.cols());
    if (!s.packed || !s.buffers ||
        !s.packed->forward.multiply(x.data(), in_, x.cols(), y.data(), out_, *s.buffers)) {
      product(s.buffers, weights(p), x, y, false);
    }
    y.colwise() += bias(p);
  }
  void do_backward(const S* p, const Mat<S>& x, const Mat<S>&, const Mat<S>& dy, S* g, Mat<S>* dx,
                   LayerScratch<S>& s) const override {
    if (s.batch_dy) {
      s.batch_x->middleCols(s.batch_column, x.cols()) = x;
      s.batch_dy->middleCols(s.batch_column, dy.cols()) = dy;
    } else {
      Eigen::Map<Mat<S>> gw(g, out_, in_);
      Eigen::Map<Eigen::Matrix<S, Eigen::Dynamic, 1>> gb(g + in_ * out_, out_);
      product(s.buffers, dy, x.transpose(), gw, true);
      gb += dy.rowwise().sum();
    }
    if (!dx) return;
    dx->resize(in_, dy.cols());
    if (!s.packed || !s.buffers ||
        !s.packed->backward.multiply(dy.data(), out_, dy.cols(), dx->data(), in_, *s.buffers)) {
      product(s.buffers, weights(p).transpose(), dy, *dx, false);
    }
  }

  Eigen::Map<const Mat<S>> weights(const S* p) const { return {p, out_, in_}; }
  Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>> bias(const S* p) const {
    return {p + in_ * out_, out_};
  }
  // a part of the batch gradient: large enough for Eigen's kernel, small enough that the big
  // layers give 12 and 13 parts, enough for the threads
  static constexpr Eigen::Index kGradientPart = 256;
  Eigen::Index in_, out_;
};

// y = max(0, x)
template <typename S>
class Relu : public Layer<S> {
 public:
  explicit Relu(Eigen::Index size) : size_(size) {}
  std::string name() const override { return "ReLU " + std::to_string(size_); }
  Eigen::Index input_size() const override { return size_; }
  Eigen::Index output_size() const override { return size_; }

 private:
  void do_forward(const S*, const Mat<S>& x, Mat<S>& y, LayerScratch<S>&) const override {
    y = x.cwiseMax(S(0));
  }
  void do_backward(const S*, const Mat<S>&, const Mat<S>& y, const Mat<S>& dy, S*, Mat<S>* dx,
                   LayerScratch<S>&) const override {
    if (dx) *dx = (y.array() > S(0)).select(dy, S(0));
  }

  Eigen::Index size_;
};

}  // namespace ruda::nn
