#include "engine/util/quantiles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace ruda {
namespace {

// the expected values are numpy's default (method="linear", Hyndman and Fan type 7), worked by
// hand: h = (n - 1) q, then x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h])

TEST(QuantileTest, MedianOfOddAndEvenCounts) {
  EXPECT_DOUBLE_EQ(median({5}), 5);
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(median({1, 2, 3, 4}), 2.5);
  EXPECT_DOUBLE_EQ(median({4, -1, 10, 2}), 3);  // sorted -1 2 4 10
  EXPECT_DOUBLE_EQ(median({7, 7, 7, 1}), 7);
}

TEST(QuantileTest, MatchesNumpysLinearDefinition) {
  // np.quantile([1, 2, 3, 4], [0.25, 0.75]) == [1.75, 3.25]
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4}, 0.75), 3.25);
  // np.quantile([10, 20, 30, 40, 50], 0.1) == 14 (h = 0.4)
  EXPECT_DOUBLE_EQ(quantile({10, 20, 30, 40, 50}, 0.1), 14);
  // np.percentile([1, 3, 7, 15, 31], 30) == 3.8 (h = 1.2)
  EXPECT_DOUBLE_EQ(quantile({1, 3, 7, 15, 31}, 0.3), 3.8);
  // np.quantile([2.5, -1, 4, 0], 0.6) == 2.0 (sorted -1 0 2.5 4, h = 1.8)
  EXPECT_DOUBLE_EQ(quantile({2.5, -1, 4, 0}, 0.6), 2.0);
  // a point exactly on an order statistic (h = 2)
  EXPECT_DOUBLE_EQ(quantile({0, 10, 20, 30, 40}, 0.5), 20);
  EXPECT_DOUBLE_EQ(quantile({1, 2}, 0.5), 1.5);
}

TEST(QuantileTest, TheEndsAreTheMinimumAndMaximum) {
  const std::vector<double> v = {8, -3, 5, 12, 0};
  EXPECT_DOUBLE_EQ(quantile(v, 0), -3);
  EXPECT_DOUBLE_EQ(quantile(v, 1), 12);
  EXPECT_DOUBLE_EQ(quantile({42}, 0), 42);
  EXPECT_DOUBLE_EQ(quantile({42}, 1), 42);
  EXPECT_DOUBLE_EQ(quantile({42}, 0.3), 42);
}

TEST(QuantileTest, InputOrderDoesNotMatter) {
  const std::vector<double> sorted = {10, 20, 30, 40, 50};
  const std::vector<double> shuffled = {40, 10, 50, 30, 20};
  for (double q : {0.0, 0.1, 0.25, 0.5, 0.6, 0.75, 0.9, 1.0}) {
    EXPECT_DOUBLE_EQ(quantile(shuffled, q), quantile_of_sorted(sorted, q)) << q;
  }
  EXPECT_DOUBLE_EQ(median(shuffled), 30);
}

TEST(QuantileTest, QuantileOfSortedTakesItsInputAsSorted) {
  EXPECT_DOUBLE_EQ(quantile_of_sorted({1, 2, 3, 4}, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile_of_sorted({-5, 0, 5}, 0.5), 0);
  // it does not sort: the interpolation runs over the order given
  EXPECT_DOUBLE_EQ(quantile_of_sorted({3, 1, 2}, 0.5), 1);
}

TEST(QuantileTest, NoValuesGiveNan) {
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(quantile({}, 0.25)));
  EXPECT_TRUE(std::isnan(quantile_of_sorted({}, 0.5)));
}

// as numpy: an order statistic, or a point between equal ones, is taken as it is, so infinities
// give no inf - inf
TEST(QuantileTest, InfinitiesAreOrderStatisticsLikeAnyOther) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(median({-inf, 0, inf}), 0);
  EXPECT_EQ(median({1, inf, inf}), inf);
  EXPECT_EQ(quantile({-inf, 1}, 0), -inf);
  EXPECT_EQ(quantile({1, inf}, 0.5), inf);  // between 1 and inf: numpy gives inf too
}

TEST(QuantileTest, ANanAmongTheValuesGivesNan) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(median({1, nan, 3})));
  EXPECT_TRUE(std::isnan(median({nan})));
  // even where the NaN would not be an order statistic that q reaches
  EXPECT_TRUE(std::isnan(quantile({nan, 1, 2, 3, 4}, 0)));
  EXPECT_TRUE(std::isnan(quantile({1, 2, 3, 4, nan}, 1)));
}

}  // namespace
}  // namespace ruda
