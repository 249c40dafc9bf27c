// Layers of the auto-encoder, written with Eigen, each with a forward and a backward pass.
//
// A batch is a matrix with one column per sample (features x batch). Convolutional layers read
// and write their features channel-major: feature c * length + t is channel c at time t, which
// is how the observation streams are laid out, so flattening costs nothing. Parameters live in
// one flat vector owned by the network; a layer sees its slice (weights first, then biases).
// Templated on the scalar: float for training, double for the gradient checks in tests.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstddef>

namespace ruda::nn {

template <typename S>
using Mat = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;

template <typename S>
class Layer {
 public:
  virtual ~Layer() = default;
  virtual std::size_t parameter_count() const { return 0; }
  virtual Eigen::Index input_size() const = 0;
  virtual Eigen::Index output_size() const = 0;
  // fan-in for initialisation (0: no parameters)
  virtual Eigen::Index fan_in() const { return 0; }
  // y = f(x; params)
  virtual void forward(const S* params, const Mat<S>& x, Mat<S>& y) const = 0;
  // given x, y = f(x) and dL/dy: adds dL/dparams to grads and, when dx is given, sets dL/dx
  virtual void backward(const S* params, const Mat<S>& x, const Mat<S>& y, const Mat<S>& dy,
                        S* grads, Mat<S>* dx) const = 0;
};

// y = W x + b, W (out x in)
template <typename S>
class Linear : public Layer<S> {
 public:
  Linear(Eigen::Index in, Eigen::Index out) : in_(in), out_(out) {}
  std::size_t parameter_count() const override { return in_ * out_ + out_; }
  Eigen::Index input_size() const override { return in_; }
  Eigen::Index output_size() const override { return out_; }
  Eigen::Index fan_in() const override { return in_; }

  void forward(const S* p, const Mat<S>& x, Mat<S>& y) const override {
    y.noalias() = weights(p) * x;
    y.colwise() += bias(p);
  }
  void backward(const S* p, const Mat<S>& x, const Mat<S>&, const Mat<S>& dy, S* g,
                Mat<S>* dx) const override {
    Eigen::Map<Mat<S>> gw(g, out_, in_);
    Eigen::Map<Eigen::Matrix<S, Eigen::Dynamic, 1>> gb(g + in_ * out_, out_);
    gw.noalias() += dy * x.transpose();
    gb += dy.rowwise().sum();
    if (dx) dx->noalias() = weights(p).transpose() * dy;
  }

 private:
  Eigen::Map<const Mat<S>> weights(const S* p) const { return {p, out_, in_}; }
  Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>> bias(const S* p) const {
    return {p + in_ * out_, out_};
  }
  Eigen::Index in_, out_;
};

// y = max(0, x)
template <typename S>
class Relu : public Layer<S> {
 public:
  explicit Relu(Eigen::Index size) : size_(size) {}
  Eigen::Index input_size() const override { return size_; }
  Eigen::Index output_size() const override { return size_; }
  void forward(const S*, const Mat<S>& x, Mat<S>& y) const override { y = x.cwiseMax(S(0)); }
  void backward(const S*, const Mat<S>&, const Mat<S>& y, const Mat<S>& dy, S*,
                Mat<S>* dx) const override {
    if (dx) *dx = (y.array() > S(0)).select(dy, S(0));
  }

 private:
  Eigen::Index size_;
};

// 1-D convolution, stride 1, no padding: (c_in x length) -> (c_out x length - k + 1);
// W (c_out x c_in * k) with W(o, i * k + j) the weight of input channel i at offset j
template <typename S>
class Conv1d : public Layer<S> {
 public:
  Conv1d(Eigen::Index c_in, Eigen::Index c_out, Eigen::Index k, Eigen::Index length)
      : c_in_(c_in), c_out_(c_out), k_(k), l_in_(length), l_out_(length - k + 1) {}
  std::size_t parameter_count() const override { return c_out_ * c_in_ * k_ + c_out_; }
  Eigen::Index input_size() const override { return c_in_ * l_in_; }
  Eigen::Index output_size() const override { return c_out_ * l_out_; }
  Eigen::Index fan_in() const override { return c_in_ * k_; }

  void forward(const S* p, const Mat<S>& x, Mat<S>& y) const override {
    const Eigen::Index batch = x.cols();
    Mat<S> patches = im2col(x);  // (c_in k x l_out batch)
    Mat<S> z = weights(p) * patches;
    z.colwise() += bias(p);
    // (c_out x l_out batch) -> (c_out l_out x batch)
    y.resize(output_size(), batch);
    for (Eigen::Index b = 0; b < batch; ++b)
      for (Eigen::Index o = 0; o < c_out_; ++o)
        y.col(b).segment(o * l_out_, l_out_) = z.row(o).segment(b * l_out_, l_out_).transpose();
  }

  void backward(const S* p, const Mat<S>& x, const Mat<S>&, const Mat<S>& dy, S* g,
                Mat<S>* dx) const override {
    const Eigen::Index batch = x.cols();
    Mat<S> dz(c_out_, l_out_ * batch);
    for (Eigen::Index b = 0; b < batch; ++b)
      for (Eigen::Index o = 0; o < c_out_; ++o)
        dz.row(o).segment(b * l_out_, l_out_) = dy.col(b).segment(o * l_out_, l_out_).transpose();
    Mat<S> patches = im2col(x);
    Eigen::Map<Mat<S>> gw(g, c_out_, c_in_ * k_);
    Eigen::Map<Eigen::Matrix<S, Eigen::Dynamic, 1>> gb(g + c_out_ * c_in_ * k_, c_out_);
    gw.noalias() += dz * patches.transpose();
    gb += dz.rowwise().sum();
    if (!dx) return;
    Mat<S> dpatches = weights(p).transpose() * dz;
    dx->setZero(input_size(), batch);
    for (Eigen::Index b = 0; b < batch; ++b)
      for (Eigen::Index i = 0; i < c_in_; ++i)
        for (Eigen::Index j = 0; j < k_; ++j)
          dx->col(b).segment(i * l_in_ + j, l_out_) +=
              dpatches.row(i * k_ + j).segment(b * l_out_, l_out_).transpose();
  }

 private:
  Mat<S> im2col(const Mat<S>& x) const {
    const Eigen::Index batch = x.cols();
    Mat<S> patches(c_in_ * k_, l_out_ * batch);
    for (Eigen::Index b = 0; b < batch; ++b)
      for (Eigen::Index i = 0; i < c_in_; ++i)
        for (Eigen::Index j = 0; j < k_; ++j)
          patches.row(i * k_ + j).segment(b * l_out_, l_out_) =
              x.col(b).segment(i * l_in_ + j, l_out_).transpose();
    return patches;
  }
  Eigen::Map<const Mat<S>> weights(const S* p) const { return {p, c_out_, c_in_ * k_}; }
  Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>> bias(const S* p) const {
    return {p + c_out_ * c_in_ * k_, c_out_};
  }
  Eigen::Index c_in_, c_out_, k_, l_in_, l_out_;
};

// 1-D transposed convolution, stride 1, no padding: (c_in x length) -> (c_out x length + k - 1);
// W (c_out * k x c_in) with W(o * k + j, i) the weight from input channel i to output channel o
// at offset j: y(o, t + j) += W(o * k + j, i) x(i, t)
template <typename S>
class ConvTranspose1d : public Layer<S> {
 public:
  ConvTranspose1d(Eigen::Index c_in, Eigen::Index c_out, Eigen::Index k, Eigen::Index length)
      : c_in_(c_in), c_out_(c_out), k_(k), l_in_(length), l_out_(length + k - 1) {}
  std::size_t parameter_count() const override { return c_out_ * k_ * c_in_ + c_out_; }
  Eigen::Index input_size() const override { return c_in_ * l_in_; }
  Eigen::Index output_size() const override { return c_out_ * l_out_; }
  Eigen::Index fan_in() const override { return c_in_ * k_; }

  void forward(const S* p, const Mat<S>& x, Mat<S>& y) const override {
    const Eigen::Index batch = x.cols();
    Mat<S> cols = weights(p) * channels_by_time(x);  // (c_out k x l_in batch)
    y.resize(output_size(), batch);
    for (Eigen::Index b = 0; b < batch; ++b) {
      for (Eigen::Index o = 0; o < c_out_; ++o) {
        auto out = y.col(b).segment(o * l_out_, l_out_);
        out.setConstant(bias(p)[o]);
        for (Eigen::Index j = 0; j < k_; ++j)
          out.segment(j, l_in_) += cols.row(o * k_ + j).segment(b * l_in_, l_in_).transpose();
      }
    }
  }

  void backward(const S* p, const Mat<S>& x, const Mat<S>&, const Mat<S>& dy, S* g,
                Mat<S>* dx) const override {
    const Eigen::Index batch = x.cols();
    Mat<S> dcols(c_out_ * k_, l_in_ * batch);
    Eigen::Map<Eigen::Matrix<S, Eigen::Dynamic, 1>> gb(g + c_out_ * k_ * c_in_, c_out_);
    for (Eigen::Index b = 0; b < batch; ++b) {
      for (Eigen::Index o = 0; o < c_out_; ++o) {
        auto d = dy.col(b).segment(o * l_out_, l_out_);
        gb[o] += d.sum();
        for (Eigen::Index j = 0; j < k_; ++j)
          dcols.row(o * k_ + j).segment(b * l_in_, l_in_) = d.segment(j, l_in_).transpose();
      }
    }
    Mat<S> xr = channels_by_time(x);
    Eigen::Map<Mat<S>> gw(g, c_out_ * k_, c_in_);
    gw.noalias() += dcols * xr.transpose();
    if (!dx) return;
    Mat<S> dxr = weights(p).transpose() * dcols;  // (c_in x l_in batch)
    dx->resize(input_size(), batch);
    for (Eigen::Index b = 0; b < batch; ++b)
      for (Eigen::Index i = 0; i < c_in_; ++i)
        dx->col(b).segment(i * l_in_, l_in_) = dxr.row(i).segment(b * l_in_, l_in_).transpose();
  }

 private:
  // (c_in l_in x batch) -> (c_in x l_in batch)
  Mat<S> channels_by_time(const Mat<S>& x) const {
    const Eigen::Index batch = x.cols();
    Mat<S> xr(c_in_, l_in_ * batch);
    for (Eigen::Index b = 0; b < batch; ++b)
      for (Eigen::Index i = 0; i < c_in_; ++i)
        xr.row(i).segment(b * l_in_, l_in_) = x.col(b).segment(i * l_in_, l_in_).transpose();
    return xr;
  }
  Eigen::Map<const Mat<S>> weights(const S* p) const { return {p, c_out_ * k_, c_in_}; }
  Eigen::Map<const Eigen::Matrix<S, Eigen::Dynamic, 1>> bias(const S* p) const {
    return {p + c_out_ * k_ * c_in_, c_out_};
  }
  Eigen::Index c_in_, c_out_, k_, l_in_, l_out_;
};

}  // namespace ruda::nn
