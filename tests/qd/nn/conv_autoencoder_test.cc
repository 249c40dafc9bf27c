#include "qd/nn/conv_autoencoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>
#include <vector>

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

// ruda's earlier training: mini-batches (of 32) with a patience above the epochs, so every
// epoch runs, several steps each, and Adam's state carried from one training to the next
AutoEncoderConfig small_config(int threads) {
  AutoEncoderConfig c;
  c.shape = {4, 12, 8, 3, 16, 2};
  c.stopping = EarlyStopping::kPatience;
  c.reset_optimiser = false;
  c.batch_size = 32;
  c.max_epochs = 60;
  c.patience = 60;
  c.learning_rate = 3e-3;
  c.threads = threads;
  return c;
}

// the lab's training: full batches, the rising window, Adam anew, the last weights
AutoEncoderConfig lab_config(int threads) {
  AutoEncoderConfig c;
  c.shape = {4, 12, 8, 3, 16, 2};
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
  // hidden 300: the Linear layers' batch gradients in two parts each, run by either thread
  for (int hidden : {16, 300})
    for (bool lab : {false, true}) {
      RowMatrix encoded[2];
      for (int threads : {1, 2}) {
        Rng data_rng(3), rng(4);
        RowMatrix x = structured_rows(600, data_rng);  // > 500 rows: with validation splits
        // mini-batches of 32, then the lab's one batch of 450 rows an epoch
        AutoEncoderConfig c = lab ? lab_config(threads) : small_config(threads);
        c.shape.hidden = hidden;
        c.max_epochs = 5;
        ConvAutoEncoder ae(c, rng);
        ae.train(x, rng);
        encoded[threads - 1] = ae.encode(x);
      }
      ASSERT_EQ(encoded[0].size(), encoded[1].size());
      EXPECT_EQ(
          std::memcmp(encoded[0].data(), encoded[1].data(), encoded[0].size() * sizeof(double)), 0)
          << "hidden " << hidden << (lab ? ", the lab's training" : ", mini-batches");
    }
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

TEST(ConvAutoEncoderTest, TheWindowHasRisenWhenItsMeanIsAboveItsOldestError) {
  // the lab's test on a ring of 5: epoch e's error at e % 5, the oldest at (e + 1) % 5
  EXPECT_FALSE(validation_error_has_risen({5, 4, 3, 2, 1}, 4));  // falling
  EXPECT_TRUE(validation_error_has_risen({1, 2, 3, 4, 5}, 4));   // rising
  EXPECT_FALSE(validation_error_has_risen({1, 2, 3, 4, 5}, 3));  // not full yet
  // epoch 7 wrote index 2; the oldest is index 3 (epoch 3's 2.0), the mean 2.2
  EXPECT_TRUE(validation_error_has_risen({2.5, 2.5, 2.0, 2.0, 2.0}, 7));
  // the same errors with the oldest at 2.5 (epoch 5 wrote index 0, the oldest is index 1)
  EXPECT_FALSE(validation_error_has_risen({2.5, 2.5, 2.0, 2.0, 2.0}, 5));
  EXPECT_FALSE(validation_error_has_risen({3, 3, 3, 3, 3}, 9));  // flat: not risen
  EXPECT_FALSE(validation_error_has_risen({1}, 0));              // a window of one never rises
}

TEST(ConvAutoEncoderTest, TheLabsTrainingTakesOneStepAnEpochAndStopsWhenTheErrorRises) {
  Rng data_rng(20), rng(21);
  const RowMatrix x = structured_rows(1000, data_rng);
  AutoEncoderConfig c = lab_config(2);
  c.max_rows = 600;  // 600 of the 1000 rows each epoch: floor(75 %) = 450 trained on
  ConvAutoEncoder ae(c, rng);
  nn::TrainingProfile profile;
  const TrainingReport r = ae.train(x, rng, &profile);
  EXPECT_GE(r.epochs, 5);  // not before the window is full
  EXPECT_LT(r.epochs, c.max_epochs);
  EXPECT_EQ(profile.steps, r.epochs);  // the training rows in one batch
  const AutoEncoderConfig defaults;
  EXPECT_EQ(defaults.batch_size, 20000);
  EXPECT_EQ(defaults.max_epochs, 10000);
  EXPECT_EQ(defaults.window, 5);
  EXPECT_EQ(defaults.max_rows, 10000);
  EXPECT_TRUE(defaults.reset_optimiser);
  EXPECT_EQ(defaults.stopping, EarlyStopping::kRisingWindow);

  // three epochs on 600 of the rows against three on all 1000: 450 rows a step against 750
  double flop[2];
  for (int all : {0, 1}) {
    Rng rng2(21);
    c.max_epochs = 3;
    c.max_rows = all ? 10000 : 600;
    ConvAutoEncoder capped(c, rng2);
    EXPECT_EQ(capped.train(x, rng2, &profile).epochs, 3);
    EXPECT_EQ(profile.steps, 3);
    flop[all] = profile.training_flop;
  }
  EXPECT_DOUBLE_EQ(flop[0] / flop[1], 450.0 / 750.0);
}

TEST(ConvAutoEncoderTest, TheLabsTrainingStartsAdamAnewAndKeepsTheWeights) {
  // two trainings with Adam reset equal one training from the first one's weights with a new
  // Adam, bit for bit; without the reset the second training starts from Adam's moments
  Rng data_rng(22);
  const RowMatrix a = structured_rows(300, data_rng), b = structured_rows(300, data_rng);
  for (bool reset : {true, false}) {
    AutoEncoderConfig c = lab_config(2);
    c.max_epochs = 4;
    c.reset_optimiser = reset;
    Rng rng(23);
    ConvAutoEncoder twice(c, rng);
    twice.train(a, rng);
    ConvAutoEncoder::State after_first = twice.state();
    Rng from_here = rng;
    twice.train(b, rng);

    Rng init(99);  // its own weights, replaced by the first training's
    ConvAutoEncoder fresh(c, init);
    after_first.adam_m.setZero();
    after_first.adam_v.setZero();
    after_first.adam_t = 0;
    fresh.set_state(after_first);
    fresh.train(b, from_here);
    const bool same = std::memcmp(twice.state().params.data(), fresh.state().params.data(),
                                  sizeof(float) * fresh.state().params.size()) == 0;
    EXPECT_EQ(same, reset) << "reset " << reset;
  }
}

TEST(ConvAutoEncoderTest, ChunksOfABatchGiveTheWholeBatchsStep) {
  // one Adam step on 450 rows in one chunk or in chunks of 64 (the lanes adding their slices'
  // gradients chunk after chunk): the same step up to rounding. Adam's epsilon at 1 makes the
  // step about lr times the gradient, so that the comparison sees the gradient itself
  Rng data_rng(24);
  const RowMatrix x = structured_rows(450, data_rng);  // <= 500: all rows trained on
  Eigen::VectorXf step[2];
  for (int chunked : {0, 1}) {
    AutoEncoderConfig c = lab_config(2);
    c.max_epochs = 1;
    c.adam_epsilon = 1;
    c.chunk_rows = chunked ? 64 : 10000;
    Rng rng(25);
    ConvAutoEncoder ae(c, rng);
    const Eigen::VectorXf before = ae.state().params;
    ae.train(x, rng);
    step[chunked] = ae.state().params - before;
  }
  ASSERT_GT(step[0].norm(), 0);
  EXPECT_LT((step[1] - step[0]).norm(), 1e-4 * step[0].norm());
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
  // encoding in one batch or row by row gives the same codes, bit for bit
  RowMatrix one = ae.encode(x.topRows(1));
  EXPECT_EQ(std::memcmp(one.data(), z.data(), sizeof(double) * one.size()), 0);
}

}  // namespace
}  // namespace ruda

namespace ruda {
namespace {

// paper-shaped rows (18 streams x 30 samples) from 3 hidden factors and noise
RowMatrix paper_rows(int n, Rng& rng) {
  RowMatrix x(n, 18 * 30);
  for (int i = 0; i < n; ++i) {
    const double a = rng.uniform(-1, 1), b = rng.uniform(-1, 1), c = rng.uniform(-1, 1);
    for (int s = 0; s < 18; ++s)
      for (int t = 0; t < 30; ++t)
        x(i, s * 30 + t) = a * std::sin(t * (s + 1) / 9.0) + b * (s - 8.5) / 9 +
                           c * std::cos(t / 5.0 + s) + 0.1 * rng.uniform(-1, 1);
  }
  return x;
}

bool same_row(const RowMatrix& a, Eigen::Index i, const RowMatrix& b, Eigen::Index j) {
  return std::memcmp(a.row(i).data(), b.row(j).data(), sizeof(double) * a.cols()) == 0;
}

TEST(ConvAutoEncoderTest, EachRowsCodeIsTheSameBitForBitInAnyCall) {
  // the paper's shape, where the products are large enough for Eigen's blocked kernels
  Rng data_rng(10), rng(11);
  const RowMatrix x = paper_rows(200, data_rng);
  AutoEncoderConfig c;
  c.max_epochs = 1;
  c.threads = 2;
  ConvAutoEncoder ae(c, rng);
  ae.train(x, rng);
  const RowMatrix all = ae.encode(x);

  // groups of rows of every size around the chunk width, from several offsets
  for (int size : {1, 2, 3, 63, 64, 65, 127, 129, 200}) {
    for (int first : {0, 1, 70, 200 - size}) {
      if (first + size > 200) continue;
      const RowMatrix part = ae.encode(x.middleRows(first, size));
      for (int i = 0; i < size; ++i) {
        EXPECT_TRUE(same_row(part, i, all, first + i)) << size << " rows from " << first;
      }
    }
  }
  // shuffled, with repeats, and with one thread
  std::vector<Eigen::Index> order(200);
  std::iota(order.begin(), order.end(), 0);
  for (std::size_t i = order.size(); i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  order.insert(order.end(), {5, 5, 199, 0});
  RowMatrix shuffled(static_cast<Eigen::Index>(order.size()), x.cols());
  for (std::size_t i = 0; i < order.size(); ++i) shuffled.row(i) = x.row(order[i]);
  const RowMatrix codes = ae.encode(shuffled);
  for (std::size_t i = 0; i < order.size(); ++i) {
    EXPECT_TRUE(same_row(codes, static_cast<Eigen::Index>(i), all, order[i])) << "row " << i;
  }
  ConvAutoEncoder one_thread(c, rng);
  ConvAutoEncoder::State state = ae.state();
  one_thread.set_state(state);
  const RowMatrix again = one_thread.encode(x);
  EXPECT_EQ(std::memcmp(again.data(), all.data(), sizeof(double) * all.size()), 0);
}

TEST(ConvAutoEncoderTest, ProfileTimesEveryPartAndChangesNoResult) {
  RowMatrix encoded[2];
  ConvAutoEncoder::State states[2];
  TrainingReport reports[2];
  nn::TrainingProfile profile;
  for (int profiled : {0, 1}) {
    Rng data_rng(12), rng(13);
    const RowMatrix x = structured_rows(600, data_rng);  // > 500 rows: with validation splits
    AutoEncoderConfig c = small_config(1);  // one thread: the lanes' times add up to their wall
    c.max_epochs = 4;
    ConvAutoEncoder ae(c, rng);
    reports[profiled] = profiled ? ae.train(x, rng, &profile) : ae.train(x, rng);
    encoded[profiled] = ae.encode(x);
    states[profiled] = ae.state();
  }
  EXPECT_EQ(std::memcmp(encoded[0].data(), encoded[1].data(), encoded[0].size() * sizeof(double)),
            0);
  EXPECT_EQ(std::memcmp(states[0].params.data(), states[1].params.data(),
                        states[0].params.size() * sizeof(float)),
            0);
  EXPECT_EQ(reports[0].validation_loss, reports[1].validation_loss);

  // 450 training rows a epoch in batches of 32: 15 steps
  EXPECT_EQ(profile.epochs, 4);
  EXPECT_EQ(profile.steps, 4 * 15);
  EXPECT_EQ(profile.threads, 1);
  ASSERT_EQ(profile.layers.size(), 16u);
  EXPECT_EQ(profile.layers[0].name, "Conv1d 4->8 k3");
  for (const nn::LayerProfile& l : profile.layers) {
    EXPECT_GT(l.forward_s, 0) << l.name;
    EXPECT_GT(l.backward_s, 0) << l.name;
  }
  for (double part :
       {profile.packing_s, profile.lanes_s, profile.batch_gradient_s, profile.gradient_sum_s,
        profile.optimiser_s, profile.validation_s, profile.other_s}) {
    EXPECT_GT(part, 0);
  }
  EXPECT_DOUBLE_EQ(profile.total_s, reports[1].seconds);
  const double parts = profile.packing_s + profile.lanes_s + profile.batch_gradient_s +
                       profile.gradient_sum_s + profile.optimiser_s + profile.validation_s +
                       profile.other_s;
  EXPECT_NEAR(parts, profile.total_s, 1e-9);
  // with one thread the lanes' layers and their own work are the lanes' wall time, less the
  // clock reads and loop around them
  // (no bound from below: how much of the wall time each part takes depends on the machine's
  // load, and a test asserts behaviour, not speed)
  EXPECT_LE(profile.lane_thread_s(), profile.lanes_s * 1.001);
  // 8 000 multiply-adds a sample forward (ProductsCountTheirOperations); 450 rows trained and
  // 150 validated an epoch
  EXPECT_DOUBLE_EQ(profile.training_flop, 4 * 450 * 46080.0);
  EXPECT_DOUBLE_EQ(profile.validation_flop, 4 * 150 * 16000.0);
  EXPECT_DOUBLE_EQ(profile.flops_per_s(),
                   (4 * 450 * 46080.0 + 4 * 150 * 16000.0) / profile.total_s);
  const std::string table = nn::format_profile(profile);
  EXPECT_NE(table.find("ConvTranspose1d 8->4 k3"), std::string::npos);
  EXPECT_NE(table.find("optimiser (Adam)"), std::string::npos);
  EXPECT_NE(table.find("GFLOP an epoch"), std::string::npos);
}

// the table's columns line up whatever the layers' names: the name column is as wide as the
// longest (the paper's "ConvTranspose1d 128->128 k3 F(4,3)" is wider than the default)
TEST(ConvAutoEncoderTest, ProfileTableColumnsLineUp) {
  nn::TrainingProfile profile;
  profile.epochs = 1;
  profile.layers = {{"ReLU 256", 1e-3, 2e-3}, {"ConvTranspose1d 128->128 k3 F(4,3)", 3e-3, 4e-3}};
  profile.lanes_s = profile.lane_thread_s();
  profile.total_s = 1;
  std::istringstream table(nn::format_profile(profile));
  std::string line;
  std::vector<std::size_t> ends;  // where each row's last column ends
  std::getline(table, line);      // the title
  while (std::getline(table, line) && line.rfind("arithmetic", 0) != 0) ends.push_back(line.size());
  ASSERT_EQ(ends.size(), 13u);  // the header, 2 layers, "layers", 9 other parts
  for (std::size_t e : ends) EXPECT_EQ(e, ends.front());
}

// the products' operations, counted by hand from each layer's product: (out x in) x (in x 1)
// for a Linear layer, (c_out x c_in k) x (c_in k x l_out) for a convolution, (c_out k x c_in) x
// (c_in x l_in) for a transposed one, and 6 products (c_out x c_in) x (c_in x tiles) for one
// computed with Winograd's F(4, 3), tiles = ceil(l_out / 4)
TEST(ConvAutoEncoderTest, ProductsCountTheirOperations) {
  std::size_t encoder_layers = 0;
  // small: 960 + 1536 + 1024 + 32 | 32 + 768 + 1152 + 1536 + 960 = 8000 multiply-adds
  const auto small = nn::make_autoencoder<float>({4, 12, 8, 3, 16, 2}, &encoder_layers);
  EXPECT_DOUBLE_EQ(small.inference_flops(), 2 * 8000.0);
  // training: the forward product, the weight gradient, the input gradient but the first's
  EXPECT_DOUBLE_EQ(small.training_flops(), 2 * (3 * 8000.0 - 960));
  // the hexapod's: Conv1d 128 x 54 x 28, Conv1d 128 -> 128 F(4, 3) 6 x 128 x 128 x 7,
  // Linear 3328 x 256, 256 x 10, 10 x 256, 256 x 3072, ConvTranspose1d 128 -> 128 F(4, 3)
  // twice (26 and 28 outputs: 7 tiles each), ConvTranspose1d 54 x 128 x 28
  const double winograd = 6.0 * 128 * 128 * 7;
  const double macs =
      193536.0 + winograd + 851968 + 2560 + 2560 + 786432 + winograd + winograd + 193536;
  const auto paper = nn::make_autoencoder<float>({}, &encoder_layers);
  EXPECT_DOUBLE_EQ(paper.inference_flops(), 2 * macs);
  EXPECT_DOUBLE_EQ(paper.training_flops(), 2 * (3 * macs - 193536));
}

}  // namespace
}  // namespace ruda
