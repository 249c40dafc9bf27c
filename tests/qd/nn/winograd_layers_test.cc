#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "qd/nn/conv_layers.h"
#include "qd/rng.h"
#include "tests/qd/nn/layer_test_helpers.h"

namespace ruda::nn {
namespace {

using namespace ruda::nn::testing;

template <typename Conv>
void check_winograd(Eigen::Index c_in, Eigen::Index c_out, Eigen::Index length, Rng& rng) {
  const Conv direct(c_in, c_out, 3, length, ConvAlgorithm::direct);
  const Conv winograd(c_in, c_out, 3, length, ConvAlgorithm::winograd);
  const std::string shape = winograd.name() + " length " + std::to_string(length);
  ASSERT_EQ(winograd.parameter_count(), direct.parameter_count());
  ASSERT_EQ(winograd.output_size(), direct.output_size());
  const V p = random_matrix(static_cast<Eigen::Index>(direct.parameter_count()), 1, rng);
  const M x = random_matrix(direct.input_size(), 5, rng);
  const M dy = random_matrix(direct.output_size(), 5, rng);
  const V start = random_matrix(p.size(), 1, rng);
  M y_d, y_w, dx_d, dx_w;
  V g_d = start, g_w = start;
  direct.forward(p.data(), x, y_d);
  winograd.forward(p.data(), x, y_w);
  direct.backward(p.data(), x, y_d, dy, g_d.data(), &dx_d);
  winograd.backward(p.data(), x, y_w, dy, g_w.data(), &dx_w);
  ASSERT_EQ(y_w.rows(), y_d.rows()) << shape;
  EXPECT_LE((y_w - y_d).lpNorm<Eigen::Infinity>(), 1e-12 * y_d.lpNorm<Eigen::Infinity>()) << shape;
  ASSERT_EQ(dx_w.rows(), dx_d.rows()) << shape;
  EXPECT_LE((dx_w - dx_d).lpNorm<Eigen::Infinity>(), 1e-12 * dx_d.lpNorm<Eigen::Infinity>())
      << shape;
  EXPECT_LE((g_w - g_d).lpNorm<Eigen::Infinity>(), 1e-12 * (g_d - start).lpNorm<Eigen::Infinity>())
      << shape;
  // the first layer's backward pass: no dL/dx, the same dL/dparams
  V g_first = start;
  winograd.backward(p.data(), x, y_w, dy, g_first.data(), nullptr);
  EXPECT_TRUE(same_bits(g_first, g_w)) << shape;
}

TEST(WinogradLayersTest, WinogradConvolutionsAreTheDirectOnes) {
  Rng rng(11);
  // outputs 1 ... 9 (tiles cut short at every remainder of 4), channels on and off the packet
  // width, and the paper's 128 -> 128 layers
  for (int length : {3, 4, 5, 6, 7, 8, 11}) {
    check_winograd<Conv1d<double>>(3, 5, length, rng);
    check_winograd<ConvTranspose1d<double>>(5, 3, length - 2, rng);
  }
  check_winograd<Conv1d<double>>(9, 17, 10, rng);
  check_winograd<ConvTranspose1d<double>>(17, 9, 8, rng);
  check_winograd<Conv1d<double>>(128, 128, 28, rng);
  check_winograd<ConvTranspose1d<double>>(128, 128, 24, rng);
  check_winograd<ConvTranspose1d<double>>(128, 128, 26, rng);
  // and the finite differences, as for the direct layers
  check_gradients(Conv1d<double>(3, 4, 3, 9, ConvAlgorithm::winograd), random_matrix(27, 2, rng),
                  rng);
  check_gradients(ConvTranspose1d<double>(4, 3, 3, 5, ConvAlgorithm::winograd),
                  random_matrix(20, 2, rng), rng);
}

// in float, F(4, 3) rounds differently from the direct product: against the exact (double)
// correlation, its error at the paper's 128 -> 128 shape stays within a few times the direct
// product's
TEST(WinogradLayersTest, WinogradRoundingStaysNearTheDirectProducts) {
  Rng rng(12);
  for (int transposed = 0; transposed < 2; ++transposed) {
    std::unique_ptr<Layer<float>> direct, winograd;
    std::unique_ptr<Layer<double>> exact;
    if (transposed) {
      direct = std::make_unique<ConvTranspose1d<float>>(128, 128, 3, 24, ConvAlgorithm::direct);
      winograd = std::make_unique<ConvTranspose1d<float>>(128, 128, 3, 24);
      exact = std::make_unique<ConvTranspose1d<double>>(128, 128, 3, 24, ConvAlgorithm::direct);
    } else {
      direct = std::make_unique<Conv1d<float>>(128, 128, 3, 28, ConvAlgorithm::direct);
      winograd = std::make_unique<Conv1d<float>>(128, 128, 3, 28);
      exact = std::make_unique<Conv1d<double>>(128, 128, 3, 28, ConvAlgorithm::direct);
    }
    ASSERT_NE(winograd->name().find("F(4,3)"), std::string::npos);  // chosen by default
    // inputs and weights of the sizes training sees: ReLU outputs, PyTorch's initialisation
    const double bound = 1 / std::sqrt(128.0 * 3);
    const V p =
        random_matrix(static_cast<Eigen::Index>(exact->parameter_count()), 1, rng, -bound, bound);
    const M x = random_matrix(exact->input_size(), 16, rng, 0, 1);
    M y_exact;
    Mat<float> y_direct, y_winograd;
    const Eigen::VectorXf pf = p.cast<float>();
    exact->forward(p.data(), x, y_exact);
    direct->forward(pf.data(), x.cast<float>(), y_direct);
    winograd->forward(pf.data(), x.cast<float>(), y_winograd);
    const double scale = y_exact.lpNorm<Eigen::Infinity>();
    const double e_direct = (y_direct.cast<double>() - y_exact).lpNorm<Eigen::Infinity>() / scale;
    const double e_winograd =
        (y_winograd.cast<double>() - y_exact).lpNorm<Eigen::Infinity>() / scale;
    EXPECT_GT(e_winograd, 0.0);
    EXPECT_LE(e_winograd, 5e-6) << winograd->name() << ": direct " << e_direct;
    EXPECT_LE(e_winograd, 10 * e_direct) << winograd->name();  // measured: 1.8 and 2.7 times
  }
}

TEST(WinogradLayersTest, WinogradNeedsAKernelOfThree) {
  EXPECT_THROW(Conv1d<float>(128, 128, 5, 30, ConvAlgorithm::winograd), std::invalid_argument);
  EXPECT_THROW(ConvTranspose1d<float>(128, 128, 2, 30, ConvAlgorithm::winograd),
               std::invalid_argument);
  // automatic: F(4, 3) where the kernel is 3 and both sides have 32 channels or more
  EXPECT_EQ(Conv1d<float>(128, 128, 5, 30).name(), "Conv1d 128->128 k5");
  EXPECT_EQ(Conv1d<float>(18, 128, 3, 30).name(), "Conv1d 18->128 k3");
  EXPECT_EQ(Conv1d<float>(32, 32, 3, 30).name(), "Conv1d 32->32 k3 F(4,3)");
  EXPECT_EQ(ConvTranspose1d<float>(128, 18, 3, 28).name(), "ConvTranspose1d 128->18 k3");
}

}  // namespace
}  // namespace ruda::nn
