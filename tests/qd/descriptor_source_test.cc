#include "qd/descriptor_source.h"

#include <gtest/gtest.h>

#include "qd/pca_encoder.h"

namespace ruda {
namespace {

TEST(DescriptorSourceTest, MeanStreamsAreTheMeanOfEachStream) {
  Individual ind;
  ind.observation = {1, 2, 3, 10, 20, 30};  // 2 streams x 3 samples
  MeanStreamDescriptors source(2, 3);
  RowMatrix d = source.describe({&ind});
  EXPECT_DOUBLE_EQ(d(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(d(0, 1), 20.0);
  ind.observation.pop_back();
  EXPECT_THROW(source.describe({&ind}), std::invalid_argument);
}

TEST(DescriptorSourceTest, HandCodedDescriptorsComeFromTheTask) {
  Individual ind;
  ind.hand_descriptor = Eigen::Vector2d(0.25, -1);
  RowMatrix d = HandCodedDescriptors(2).describe({&ind});
  EXPECT_EQ(d(0, 1), -1);
  EXPECT_THROW(HandCodedDescriptors(3).describe({&ind}), std::invalid_argument);
}

TEST(DescriptorSourceTest, LearnedDescriptorsNeedAFirstUpdate) {
  LearnedDescriptors source(std::make_unique<PcaEncoder>(3, PcaConfig{1, false}));
  EXPECT_TRUE(source.learns());
  EXPECT_FALSE(source.ready());
  std::vector<Individual> inds(3);
  for (int i = 0; i < 3; ++i) inds[i].observation = {double(i), 2.0 * i, 0.0};
  Rng rng(1);
  source.learn({&inds[0], &inds[1], &inds[2]}, rng);
  EXPECT_TRUE(source.ready());
  RowMatrix d = source.describe({&inds[0], &inds[2]});
  EXPECT_NEAR(std::abs(d(1, 0) - d(0, 0)), std::sqrt(5.0) * 2, 1e-9);
}

TEST(DescriptorSourceTest, EncoderUpdatesFollowTheGrowingSchedule) {
  std::vector<int> due;
  for (int it = 0; it <= 210; ++it) {
    if (encoder_update_due(it)) due.push_back(it);
  }
  EXPECT_EQ(due, (std::vector<int>{0, 10, 30, 60, 100, 150, 210}));
}

// latent = w * (first two observations); counts the rows it encodes
class CountingEncoder : public Encoder {
 public:
  explicit CountingEncoder(bool independent) : independent_(independent) {}
  int latent_dimension() const override { return 2; }
  int input_dimension() const override { return 2; }
  TrainingReport train(const RowMatrix&, Rng&) override {
    weight_ += 1;
    weights_changed();
    return {};
  }
  RowMatrix encode(const RowMatrix& x) const override {
    encoded_rows += x.rows();
    return weight_ * x;
  }
  double reconstruction_loss(const RowMatrix&) const override { return 0; }
  bool encodes_rows_independently() const override { return independent_; }
  mutable long encoded_rows = 0;

 private:
  bool independent_;
  double weight_ = 0;
};

TEST(DescriptorSourceTest, LatentsAreKeptUntilTheEncoderChanges) {
  auto owned = std::make_unique<CountingEncoder>(true);
  CountingEncoder& encoder = *owned;
  LearnedDescriptors source(std::move(owned));
  std::vector<Individual> inds(4);
  for (int i = 0; i < 4; ++i) inds[i].observation = {double(i), -1.0 * i};
  Rng rng(1);
  source.learn({&inds[0]}, rng);  // weight 1
  const RowMatrix first = source.describe({&inds[0], &inds[1], &inds[2]});
  EXPECT_EQ(encoder.encoded_rows, 3);
  // described again, with a newcomer: only the newcomer is encoded, and the rows are the same
  const RowMatrix second = source.describe({&inds[3], &inds[2], &inds[0], &inds[1]});
  EXPECT_EQ(encoder.encoded_rows, 4);
  EXPECT_EQ(second.row(1), first.row(2));
  EXPECT_EQ(second(0, 0), 3.0);
  // a copy keeps what its original was given
  const Individual copy = inds[1];
  source.describe({&copy});
  EXPECT_EQ(encoder.encoded_rows, 4);
  // a new encoder state: everything encoded anew, with the new weights
  source.learn({&inds[0]}, rng);  // weight 2
  const RowMatrix third = source.describe({&inds[0], &inds[1], &copy});
  EXPECT_EQ(encoder.encoded_rows, 7);
  EXPECT_EQ(third(1, 0), 2.0);
  EXPECT_EQ(third(2, 1), -2.0);
}

TEST(DescriptorSourceTest, AnEncoderThatMixesRowsIsNeverCached) {
  auto owned = std::make_unique<CountingEncoder>(false);
  CountingEncoder& encoder = *owned;
  LearnedDescriptors source(std::move(owned));
  std::vector<Individual> inds(2);
  for (int i = 0; i < 2; ++i) inds[i].observation = {double(i), 1.0};
  Rng rng(1);
  source.learn({&inds[0]}, rng);
  source.describe({&inds[0], &inds[1]});
  source.describe({&inds[0], &inds[1]});
  EXPECT_EQ(encoder.encoded_rows, 4);
  EXPECT_EQ(inds[0].cached_latent_revision, 0u);
}

}  // namespace
}  // namespace ruda
