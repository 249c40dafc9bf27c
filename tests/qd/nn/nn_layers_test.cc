#include "qd/nn/nn_layers.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "qd/nn/autoencoder_net.h"
#include "qd/nn/conv_layers.h"
#include "qd/rng.h"
#include "tests/qd/nn/layer_test_helpers.h"

namespace ruda::nn {
namespace {

using namespace ruda::nn::testing;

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

TEST(NnLayersTest, TransposeCopiesEveryElementAndAddsTheBias) {
  Rng rng(7);
  // sizes around the packet width (8 floats, 4 doubles), inside larger leading dimensions
  for (int rows : {1, 3, 8, 13, 26}) {
    for (int cols : {1, 4, 9, 30}) {
      const Mat<float> src = random_of<float>(rows + 2, cols, rng);
      const Mat<float> bias = random_of<float>(rows, 1, rng);
      Mat<float> dst = Mat<float>::Zero(cols + 1, rows), with_bias = dst;
      detail::transpose(src.data(), src.rows(), rows, cols, dst.data(), dst.rows());
      detail::transpose(src.data(), src.rows(), rows, cols, with_bias.data(), with_bias.rows(),
                        bias.data());
      for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
          EXPECT_EQ(dst(c, r), src(r, c));
          EXPECT_EQ(with_bias(c, r), src(r, c) + bias(r));
        }
      }
      EXPECT_EQ(dst.row(cols).norm(), 0.0f) << "wrote past the block";
    }
  }
}

// c = a b through PackedLhs equals Eigen's product bit for bit, or PackedLhs declines
template <typename S, int Order>
void check_packed_product(Eigen::Index rows, Eigen::Index depth, Eigen::Index packed_cols,
                          Eigen::Index cols, bool expect_used, Rng& rng) {
  Eigen::setNbThreads(1);  // Eigen's own threads would be another code path
  // Order == RowMajor: a is the transpose of a column-major (depth x rows) matrix
  const Mat<S> stored =
      Order == Eigen::ColMajor ? random_of<S>(rows, depth, rng) : random_of<S>(depth, rows, rng);
  const Mat<S> a = Order == Eigen::ColMajor ? stored : Mat<S>(stored.transpose());
  const Mat<S> b = random_of<S>(depth, cols, rng);
  PackedLhs<S, Order> packed;
  packed.pack(stored.data(), rows, depth, stored.rows(), packed_cols);
  Mat<S> c(rows, cols), expected;
  GemmBuffers<S> buffers;
  const bool used = packed.multiply(b.data(), depth, cols, c.data(), rows, buffers);
  EXPECT_EQ(used, expect_used) << rows << " x " << depth << " x " << cols;
  if (Order == Eigen::ColMajor) {
    expected.noalias() = Eigen::Map<const Mat<S>>(stored.data(), rows, depth) * b;
  } else {
    expected.noalias() = Eigen::Map<const Mat<S>>(stored.data(), depth, rows).transpose() * b;
  }
  if (used) {
    EXPECT_TRUE(same_bits(c, expected)) << rows << " x " << depth << " x " << cols;
  }
}

TEST(NnLayersTest, PackedProductsAreEigensProductsBitForBit) {
  Rng rng(8);
  // the paper's Linear layers at the lanes' width and at others, both orientations
  check_packed_product<float, Eigen::ColMajor>(256, 3328, 16, 16, true, rng);
  check_packed_product<float, Eigen::RowMajor>(3328, 256, 16, 16, true, rng);
  check_packed_product<float, Eigen::ColMajor>(3072, 256, 16, 16, true, rng);
  check_packed_product<float, Eigen::RowMajor>(256, 3072, 16, 16, true, rng);
  check_packed_product<float, Eigen::ColMajor>(10, 256, 16, 16, true, rng);
  check_packed_product<float, Eigen::ColMajor>(256, 3328, 5, 5, true, rng);
  check_packed_product<double, Eigen::ColMajor>(300, 1000, 7, 7, true, rng);
  check_packed_product<double, Eigen::RowMajor>(1000, 300, 7, 7, true, rng);
  // packed for one width, used at another: used where the blocking agrees, exact either way
  check_packed_product<float, Eigen::ColMajor>(256, 3328, 16, 13, true, rng);
  // where Eigen takes another path the packing is not used
  check_packed_product<float, Eigen::ColMajor>(256, 3328, 16, 1, false, rng);  // one column
  check_packed_product<float, Eigen::ColMajor>(4, 5, 3, 3, false, rng);        // coefficient-wise
}

// product() through buffers equals Eigen's product bit for bit, for every storage order of the
// operands, for c = a b and c += a b, and on the paths where Eigen does not run its GEMM
template <typename S>
void check_buffered_products(Eigen::Index rows, Eigen::Index depth, Eigen::Index cols, Rng& rng) {
  Eigen::setNbThreads(1);
  const Mat<S> a = random_of<S>(rows, depth, rng), at = a.transpose();
  const Mat<S> b = random_of<S>(depth, cols, rng), bt = b.transpose();
  const Mat<S> start = random_of<S>(rows, cols, rng);
  GemmBuffers<S> buffers;
  auto check = [&](const auto& lhs, const auto& rhs) {
    for (bool add : {false, true}) {
      Mat<S> mine = start, eigen = start;
      product(&buffers, lhs, rhs, mine, add);
      product<S>(nullptr, lhs, rhs, eigen, add);
      EXPECT_TRUE(same_bits(mine, eigen)) << rows << " x " << depth << " x " << cols;
    }
  };
  check(a, b);
  check(at.transpose(), b);
  check(a, bt.transpose());
  check(at.transpose(), bt.transpose());
  check(Eigen::Map<const Mat<S>>(a.data(), rows, depth), b);
}

TEST(NnLayersTest, BufferedProductsAreEigensProductsBitForBit) {
  Rng rng(10);
  // the paper's shapes for 16 columns, some with blocking along every dimension
  check_buffered_products<float>(128, 384, 416, rng);
  check_buffered_products<float>(384, 128, 416, rng);
  check_buffered_products<float>(128, 416, 384, rng);
  check_buffered_products<float>(256, 3328, 16, rng);
  check_buffered_products<float>(256, 16, 3328, rng);
  check_buffered_products<float>(3328, 256, 16, rng);
  check_buffered_products<float>(700, 900, 650, rng);
  check_buffered_products<double>(300, 500, 37, rng);
  // odd sizes, one column, small enough for Eigen's coefficient-wise product
  check_buffered_products<float>(27, 5, 9, rng);
  check_buffered_products<float>(40, 30, 1, rng);
  check_buffered_products<float>(3, 4, 5, rng);
}

// forward and backward with the forward pass's scratch, product buffers and weights packed for
// the batch equal the passes without them, bit for bit
template <typename S>
void check_scratch_paths(const Layer<S>& layer, Eigen::Index batch, Rng& rng) {
  Eigen::setNbThreads(1);
  const V p64 = random_matrix(static_cast<Eigen::Index>(layer.parameter_count()), 1, rng);
  const Eigen::Matrix<S, Eigen::Dynamic, 1> p = p64.cast<S>();
  const Mat<S> x = random_of<S>(layer.input_size(), batch, rng);
  const Mat<S> dy = random_of<S>(layer.output_size(), batch, rng);
  Mat<S> y_plain, y_scratch, dx_plain, dx_scratch;
  Eigen::Matrix<S, Eigen::Dynamic, 1> g_plain = Eigen::Matrix<S, Eigen::Dynamic, 1>::Zero(p.size());
  Eigen::Matrix<S, Eigen::Dynamic, 1> g_scratch = g_plain;
  layer.forward(p.data(), x, y_plain);
  layer.backward(p.data(), x, y_plain, dy, g_plain.data(), &dx_plain);
  LayerScratch<S> scratch;
  GemmBuffers<S> buffers;
  scratch.buffers = &buffers;
  PackedWeights<S> packed;
  if (layer.packs_weights()) {
    layer.pack_weights(p.data(), batch, packed);
    scratch.packed = &packed;
  }
  for (int round = 0; round < 2; ++round) {  // reused buffers give the same results
    g_scratch.setZero();
    layer.forward(p.data(), x, y_scratch, scratch);
    layer.backward(p.data(), x, y_scratch, dy, g_scratch.data(), &dx_scratch, scratch);
    EXPECT_TRUE(same_bits(y_plain, y_scratch)) << layer.name();
    EXPECT_TRUE(same_bits(dx_plain, dx_scratch)) << layer.name();
    EXPECT_TRUE(same_bits(g_plain, g_scratch)) << layer.name();
  }
}

TEST(NnLayersTest, ScratchBuffersAndPackedWeightsChangeNoBit) {
  Rng rng(9);
  std::size_t encoder_layers = 0;
  Sequential<float> net = make_autoencoder<float>(AutoEncoderShape{}, &encoder_layers);
  for (std::size_t i = 0; i < net.size(); ++i) check_scratch_paths(net.layer(i), 16, rng);
  check_scratch_paths(Linear<double>(40, 30), 6, rng);
  check_scratch_paths(Conv1d<double>(3, 5, 3, 11), 3, rng);
  check_scratch_paths(ConvTranspose1d<double>(5, 3, 3, 9), 3, rng);
  check_scratch_paths(Conv1d<double>(3, 5, 3, 11, ConvAlgorithm::winograd), 3, rng);
  check_scratch_paths(ConvTranspose1d<double>(5, 3, 3, 9, ConvAlgorithm::winograd), 3, rng);
}

// a Linear layer's backward pass with batch matrices copies its x and dL/dy into them at its
// column and leaves dL/dparams to batch_gradient; the parts, in any order, are then the
// gradient over the whole batch, each element set once; and the batch's halves, the second
// added to the first, the same up to rounding, the columns past a chunk's not read
void check_batch_gradient(const Linear<double>& layer, Eigen::Index lanes, Rng& rng) {
  const Eigen::Index width = 8, n = lanes * width;
  const V p = random_matrix(static_cast<Eigen::Index>(layer.parameter_count()), 1, rng);
  const M x = random_matrix(layer.input_size(), n, rng);
  const M dy = random_matrix(layer.output_size(), n, rng);
  M y, dx_whole;
  layer.forward(p.data(), x, y);
  V whole = V::Zero(p.size());
  layer.backward(p.data(), x, y, dy, whole.data(), &dx_whole);

  M batch_x(x.rows(), n), batch_dy(dy.rows(), n);
  V untouched = V::Constant(p.size(), 7.0);
  for (Eigen::Index lane = 0; lane < lanes; ++lane) {
    LayerScratch<double> s;
    s.batch_x = &batch_x;
    s.batch_dy = &batch_dy;
    s.batch_column = lane * width;
    const M xl = x.middleCols(lane * width, width), dyl = dy.middleCols(lane * width, width);
    M yl, dxl;
    layer.forward(p.data(), xl, yl, s);
    layer.backward(p.data(), xl, yl, dyl, untouched.data(), &dxl, s);
    EXPECT_TRUE(dxl.isApprox(dx_whole.middleCols(lane * width, width), 1e-14)) << layer.name();
  }
  EXPECT_TRUE((untouched.array() == 7.0).all()) << layer.name();
  EXPECT_TRUE(same_bits(batch_x, x)) << layer.name();
  EXPECT_TRUE(same_bits(batch_dy, dy)) << layer.name();

  const Eigen::Index parts = layer.batch_gradient_parts();
  ASSERT_GE(parts, 1);
  V forward = V::Constant(p.size(), std::nan("")), backward = forward;
  GemmBuffers<double> buffers;
  for (Eigen::Index k = 0; k < parts; ++k) {
    layer.batch_gradient(batch_x, batch_dy, n, k, forward.data(), &buffers, false);
    layer.batch_gradient(batch_x, batch_dy, n, parts - 1 - k, backward.data(), nullptr, false);
  }
  EXPECT_FALSE(forward.array().isNaN().any()) << layer.name();
  EXPECT_TRUE(same_bits(forward, backward)) << layer.name();
  EXPECT_TRUE(forward.isApprox(whole, 1e-13)) << layer.name();

  const Eigen::Index half = n / 2;
  M chunk_x = M::Constant(x.rows(), n, std::nan("")),
    chunk_dy = M::Constant(dy.rows(), n, std::nan(""));
  V chunked = V::Constant(p.size(), std::nan(""));
  chunk_x.leftCols(half) = x.leftCols(half);
  chunk_dy.leftCols(half) = dy.leftCols(half);
  for (Eigen::Index k = 0; k < parts; ++k) {
    layer.batch_gradient(chunk_x, chunk_dy, half, k, chunked.data(), &buffers, false);
  }
  chunk_x.leftCols(n - half) = x.rightCols(n - half);
  chunk_dy.leftCols(n - half) = dy.rightCols(n - half);
  for (Eigen::Index k = 0; k < parts; ++k) {
    layer.batch_gradient(chunk_x, chunk_dy, n - half, k, chunked.data(), &buffers, true);
  }
  EXPECT_FALSE(chunked.array().isNaN().any()) << layer.name();
  EXPECT_TRUE(chunked.isApprox(whole, 1e-13)) << layer.name();
}

// a convolution computed with Winograd's F(4, 3) is the direct one: output, dL/dx and dL/dparams
// (added to what grads held) agree to 1e-12 in double precision
TEST(NnLayersTest, LinearBatchGradientIsTheGradientOverTheBatch) {
  Rng rng(10);
  check_batch_gradient(Linear<double>(600, 40), 3, rng);  // parts of W's columns: 256, 256, 88
  check_batch_gradient(Linear<double>(30, 700), 2, rng);  // parts of W's rows
  check_batch_gradient(Linear<double>(5, 4), 1, rng);     // one part
  EXPECT_EQ(Linear<float>(3328, 256).batch_gradient_parts(), 13);
  EXPECT_EQ(Linear<float>(256, 3072).batch_gradient_parts(), 12);
  EXPECT_EQ(Conv1d<float>(18, 128, 3, 30).batch_gradient_parts(), 0);
}

TEST(NnLayersTest, LayersHaveNames) {
  EXPECT_EQ(Conv1d<float>(18, 128, 3, 30).name(), "Conv1d 18->128 k3");
  EXPECT_EQ(ConvTranspose1d<float>(128, 18, 3, 28).name(), "ConvTranspose1d 128->18 k3");
  EXPECT_EQ(Linear<float>(3328, 256).name(), "Linear 3328->256");
  EXPECT_EQ(Relu<float>(256).name(), "ReLU 256");
}

}  // namespace
}  // namespace ruda::nn
