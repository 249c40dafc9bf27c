#include "qd/nn/conv_autoencoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

namespace ruda {
namespace {

// rows of 4 streams x 12 samples driven by 2 hidden factors
RowMatrix structured_rows(int n, Rng& rng) {
  RowMatrix x(n, 48);
  for (int i = 0; i < n; ++i) {
    const double a = rng.uniform(-1, 1), b = rng.uniform(-1, 1);
    for (int s = 0; s < 4; ++s)
      for (int t = 0; t < 12; ++t)
        x(i, s * 12 + t) = a * std::sin(t * (s + 1) / 4.0) + b * (s - 1.5);
  }
  return x;
}

AutoEncoderConfig small_config(int threads) {
  AutoEncoderConfig c;
  c.shape = {4, 12, 8, 3, 16, 2};
  c.batch_size = 32;
  c.max_epochs = 60;
  c.patience = 60;
  c.learning_rate = 3e-3;
  c.threads = threads;
  return c;
}

TEST(ConvAutoEncoderTest, ReconstructionLossFallsOnStructuredData) {
  Rng data_rng(1), rng(2);
  RowMatrix x = structured_rows(400, data_rng);
  AutoEncoderConfig c = small_config(2);
  c.max_epochs = 1;
  ConvAutoEncoder once(c, rng);
  const double after_one = once.train(x, rng).validation_loss;
  Rng rng2(2);
  ConvAutoEncoder ae(small_config(2), rng2);
  TrainingReport r = ae.train(x, rng2);
  EXPECT_EQ(r.epochs, 60);
  EXPECT_EQ(r.rows, 400);
  EXPECT_LT(r.validation_loss, 0.3 * after_one);
  EXPECT_NEAR(ae.reconstruction_loss(x), r.validation_loss, 1e-6);
  EXPECT_EQ(ae.encode(x).cols(), 2);
}

TEST(ConvAutoEncoderTest, TrainingIsIdenticalWhateverTheThreadCount) {
  RowMatrix encoded[2];
  for (int threads : {1, 2}) {
    Rng data_rng(3), rng(4);
    RowMatrix x = structured_rows(600, data_rng);  // > 500 rows: with validation splits
    AutoEncoderConfig c = small_config(threads);
    c.max_epochs = 5;
    ConvAutoEncoder ae(c, rng);
    ae.train(x, rng);
    encoded[threads - 1] = ae.encode(x);
  }
  ASSERT_EQ(encoded[0].size(), encoded[1].size());
  EXPECT_EQ(std::memcmp(encoded[0].data(), encoded[1].data(), encoded[0].size() * sizeof(double)),
            0);
}

TEST(ConvAutoEncoderTest, WeightsCarryOverBetweenTrainings) {
  Rng data_rng(5), rng(6);
  RowMatrix x = structured_rows(300, data_rng);
  AutoEncoderConfig c = small_config(2);
  c.max_epochs = 20;
  ConvAutoEncoder ae(c, rng);
  const double first = ae.train(x, rng).validation_loss;
  const double second = ae.train(x, rng).validation_loss;
  EXPECT_LT(second, first);
}

TEST(ConvAutoEncoderTest, EncodingBeforeTrainingIsAnError) {
  Rng rng(7);
  ConvAutoEncoder ae(small_config(1), rng);
  EXPECT_THROW(ae.encode(RowMatrix::Zero(2, 48)), std::logic_error);
}

}  // namespace
}  // namespace ruda

namespace ruda {
namespace {

TEST(ConvAutoEncoderTest, EncodesIntoTheLatentCodeTheDecoderReconstructsFrom) {
  // the latent code carries the two hidden factors: rows that differ only in them get codes
  // that differ, and the code has the latent's size, not the input's
  Rng data_rng(8), rng(9);
  RowMatrix x = structured_rows(200, data_rng);
  AutoEncoderConfig c = small_config(2);
  c.max_epochs = 5;
  ConvAutoEncoder ae(c, rng);
  ae.train(x, rng);
  RowMatrix z = ae.encode(x);
  ASSERT_EQ(z.rows(), 200);
  ASSERT_EQ(z.cols(), 2);
  // the code is the encoder's output, not a slice of the (normalised) input
  FeatureScaling scaling;
  scaling.fit(x);
  EXPECT_GT((z - scaling.apply(x).leftCols(2)).norm(), 1e-3);
  // encoding in one batch or row by row gives codes of the same size and close values
  RowMatrix one = ae.encode(x.topRows(1));
  EXPECT_NEAR((one.row(0) - z.row(0)).norm(), 0.0, 1e-5);
}

}  // namespace
}  // namespace ruda
