#include "qd/nn/nn_layers.h"

#include <gtest/gtest.h>

#include <memory>

#include "qd/nn/autoencoder_net.h"
#include "qd/rng.h"

namespace ruda::nn {
namespace {

using M = Mat<double>;
using V = Eigen::VectorXd;

M random_matrix(Eigen::Index r, Eigen::Index c, Rng& rng, double lo = -1, double hi = 1) {
  M m(r, c);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = rng.uniform(lo, hi);
  return m;
}

// L = sum(R .* f(x)) so dL/dy = R; checks dL/dx and dL/dparams against central differences
void check_gradients(const Layer<double>& layer, M x, Rng& rng) {
  V params = random_matrix(static_cast<Eigen::Index>(layer.parameter_count()), 1, rng);
  M y;
  layer.forward(params.data(), x, y);
  ASSERT_EQ(y.rows(), layer.output_size());
  ASSERT_EQ(y.cols(), x.cols());
  const M r = random_matrix(y.rows(), y.cols(), rng);
  auto loss = [&](const V& p, const M& in) {
    M out;
    layer.forward(p.data(), in, out);
    return (out.array() * r.array()).sum();
  };

  V grads = V::Zero(params.size());
  M dx;
  layer.backward(params.data(), x, y, r, grads.data(), &dx);

  const double h = 1e-6;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    M plus = x, minus = x;
    plus.data()[i] += h;
    minus.data()[i] -= h;
    const double numeric = (loss(params, plus) - loss(params, minus)) / (2 * h);
    EXPECT_NEAR(dx.data()[i], numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << "input " << i;
  }
  for (Eigen::Index i = 0; i < params.size(); ++i) {
    V plus = params, minus = params;
    plus[i] += h;
    minus[i] -= h;
    const double numeric = (loss(plus, x) - loss(minus, x)) / (2 * h);
    EXPECT_NEAR(grads[i], numeric, 1e-6 * std::max(1.0, std::abs(numeric))) << "param " << i;
  }
}

TEST(NnLayersTest, LinearGradientsMatchFiniteDifferences) {
  Rng rng(1);
  Linear<double> layer(5, 4);
  check_gradients(layer, random_matrix(5, 3, rng), rng);
}

TEST(NnLayersTest, ReluGradientsMatchFiniteDifferences) {
  Rng rng(2);
  Relu<double> layer(6);
  // away from the kink at 0, where the derivative is undefined
  M x = random_matrix(6, 3, rng, 0.1, 1.0);
  for (Eigen::Index i = 0; i < x.size(); i += 2) x.data()[i] = -x.data()[i];
  check_gradients(layer, x, rng);
}

TEST(NnLayersTest, Conv1dGradientsMatchFiniteDifferences) {
  Rng rng(3);
  Conv1d<double> layer(3, 4, 3, 7);
  EXPECT_EQ(layer.output_size(), 4 * 5);
  check_gradients(layer, random_matrix(3 * 7, 2, rng), rng);
}

TEST(NnLayersTest, ConvTranspose1dGradientsMatchFiniteDifferences) {
  Rng rng(4);
  ConvTranspose1d<double> layer(4, 3, 3, 5);
  EXPECT_EQ(layer.output_size(), 3 * 7);
  check_gradients(layer, random_matrix(4 * 5, 2, rng), rng);
}

TEST(NnLayersTest, Conv1dComputesAHandMadeConvolution) {
  // one channel in, one out, kernel (1, 2, 3), bias 0.5
  Conv1d<double> layer(1, 1, 3, 4);
  V p(4);
  p << 1, 2, 3, 0.5;
  M x(4, 1);
  x << 1, 0, 2, 1;
  M y;
  layer.forward(p.data(), x, y);
  ASSERT_EQ(y.rows(), 2);
  EXPECT_DOUBLE_EQ(y(0, 0), 1 * 1 + 2 * 0 + 3 * 2 + 0.5);
  EXPECT_DOUBLE_EQ(y(1, 0), 1 * 0 + 2 * 2 + 3 * 1 + 0.5);
}

TEST(NnLayersTest, ConvTranspose1dIsTheAdjointOfConv1d) {
  // <conv(x), y> = <x, convT(y)> with shared weights and no biases
  Rng rng(5);
  const int c_in = 3, c_out = 2, k = 3, len = 6;
  Conv1d<double> conv(c_in, c_out, k, len);
  ConvTranspose1d<double> convt(c_out, c_in, k, len - k + 1);
  // conv: W(o, i k + j); convT: W'(i k + j, o) is the same matrix transposed
  M w = random_matrix(c_out, c_in * k, rng);
  V pc(conv.parameter_count()), pt(convt.parameter_count());
  pc.setZero();
  pt.setZero();
  Eigen::Map<M>(pc.data(), c_out, c_in * k) = w;
  Eigen::Map<M>(pt.data(), c_in * k, c_out) = w.transpose();
  M x = random_matrix(c_in * len, 1, rng), y = random_matrix(c_out * (len - k + 1), 1, rng);
  M cx, ty;
  conv.forward(pc.data(), x, cx);
  convt.forward(pt.data(), y, ty);
  EXPECT_NEAR((cx.array() * y.array()).sum(), (x.array() * ty.array()).sum(), 1e-12);
}

TEST(NnLayersTest, WholeAutoEncoderGradientsMatchFiniteDifferences) {
  AutoEncoderShape shape{2, 10, 3, 3, 4, 2};
  std::size_t encoder_layers = 0;
  Sequential<double> net = make_autoencoder<double>(shape, &encoder_layers);
  EXPECT_EQ(encoder_layers, 7u);
  Rng rng(6);
  V params(net.parameter_count());
  net.initialise(params.data(), rng);
  const M x = random_matrix(shape.channels * shape.length, 2, rng);
  auto mse = [&](const V& p) {
    Workspace<double> ws;
    net.forward(p.data(), x, ws);
    EXPECT_EQ(ws.acts.back().rows(), x.rows());
    return (ws.acts.back() - x).squaredNorm() / x.size();
  };
  Workspace<double> ws;
  net.forward(params.data(), x, ws);
  V grads = V::Zero(params.size());
  net.backward(params.data(), 2 * (ws.acts.back() - x) / x.size(), ws, grads.data());
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < params.size(); i += 3) {
    V plus = params, minus = params;
    plus[i] += h;
    minus[i] -= h;
    const double numeric = (mse(plus) - mse(minus)) / (2 * h);
    EXPECT_NEAR(grads[i], numeric, 1e-7 + 1e-5 * std::abs(numeric)) << "param " << i;
  }
}

TEST(NnLayersTest, PaperShapeHasTheExpectedSizes) {
  std::size_t encoder_layers = 0;
  Sequential<float> net = make_autoencoder<float>(AutoEncoderShape{}, &encoder_layers);
  EXPECT_EQ(net.layer(0).input_size(), 18 * 30);
  EXPECT_EQ(net.layer(encoder_layers - 1).output_size(), 10);
  EXPECT_EQ(net.layer(net.size() - 1).output_size(), 18 * 30);
}

}  // namespace
}  // namespace ruda::nn
