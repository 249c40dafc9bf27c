#include "qd/container_size_control.h"

#include <gtest/gtest.h>

#include <cmath>

#include "qd/archive.h"
#include "qd/rng.h"

namespace ruda {
namespace {

TEST(ContainerSizeControlTest, ThresholdGrowsAboveTargetAndShrinksBelow) {
  SizeControlConfig c{1000, 5e-6, 10};
  EXPECT_DOUBLE_EQ(next_threshold(1.0, 0, c), 1 - 5e-3);
  EXPECT_DOUBLE_EQ(next_threshold(1.0, 2000, c), 1 + 5e-3);
  EXPECT_DOUBLE_EQ(next_threshold(1.0, 1000, c), 1.0);
  // clamped so one step never more than halves or doubles l
  SizeControlConfig wild{1000000, 1.0, 10};
  EXPECT_DOUBLE_EQ(next_threshold(1.0, 0, wild), 0.5);
}

TEST(ContainerSizeControlTest, InitialThresholdComesFromTheBoundingBox) {
  RowMatrix d(3, 2);
  d << 0, 0, 4, 1, 2, 0.5;  // box 4 x 1, volume 4
  EXPECT_NEAR(initial_threshold(d, 100), 0.5 * std::sqrt(4.0 / 100), 1e-12);
}

TEST(ContainerSizeControlTest, RefillsEveryPeriod) {
  SizeControlConfig c{100, 5e-6, 10};
  EXPECT_FALSE(refill_due(0, c));
  EXPECT_TRUE(refill_due(9, c));
  EXPECT_TRUE(refill_due(19, c));
  EXPECT_FALSE(refill_due(20, c));
}

TEST(ContainerSizeControlTest, HoldsASyntheticStreamNearItsTarget) {
  // 64 uniform points in the unit square per iteration, novelty-only competition
  EuclideanMetric euclid;
  SizeControlConfig c{400, 5e-5, 10};
  Rng rng(3);
  RowMatrix first(64, 2);
  for (Eigen::Index i = 0; i < first.size(); ++i) first.data()[i] = rng.uniform();
  Archive a({0.1, 15}, &euclid, initial_threshold(first, c.target));
  std::vector<std::size_t> sizes;
  for (int it = 0; it < 600; ++it) {
    for (int i = 0; i < 64; ++i) {
      Individual ind;
      a.add(std::move(ind), Eigen::Vector2d(rng.uniform(), rng.uniform()));
    }
    a.set_threshold(next_threshold(a.threshold(), a.size(), c));
    if (refill_due(it, c)) a.refill(a.descriptors());
    if (it >= 400) sizes.push_back(a.size());
  }
  for (std::size_t s : sizes) {
    EXPECT_GT(s, 0.8 * c.target);
    EXPECT_LT(s, 1.2 * c.target);
  }
}

}  // namespace
}  // namespace ruda
