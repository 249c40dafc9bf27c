// What the layer tests share: random matrices, finite-difference gradient checks, bit-for-bit
// comparison.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "qd/nn/nn_layers.h"
#include "qd/rng.h"

namespace ruda::nn::testing {

using M = Mat<double>;
using V = Eigen::VectorXd;

inline M random_matrix(Eigen::Index r, Eigen::Index c, Rng& rng, double lo = -1, double hi = 1) {
  M m(r, c);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = rng.uniform(lo, hi);
  return m;
}

// L = sum(R .* f(x)) so dL/dy = R; checks dL/dx and dL/dparams against central differences
inline void check_gradients(const Layer<double>& layer, M x, Rng& rng) {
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

// (memcmp with no bytes still needs pointers: an empty matrix has none)
template <typename Derived>
bool same_bits(const Eigen::PlainObjectBase<Derived>& a, const Eigen::PlainObjectBase<Derived>& b) {
  using S = typename Derived::Scalar;
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(S) * a.size()) == 0);
}

template <typename S>
Mat<S> random_of(Eigen::Index r, Eigen::Index c, Rng& rng) {
  return random_matrix(r, c, rng).cast<S>();
}

}  // namespace ruda::nn::testing
