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

}  // namespace
}  // namespace ruda
