#include "tasks/analysis/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ruda {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Hollander & Wolfe (1973), p. 69f, permeability constants of the human chorioamnion, the
// example of R's ?wilcox.test: wilcox.test(x, y, alternative = "greater") prints W = 35,
// p-value = 0.1272; enumerating all C(15, 5) = 3003 splits gives P(U >= 35) = 382 / 3003, so the
// two-sided p is 764 / 3003
const std::vector<double> kPermeabilityX = {0.80, 0.83, 1.89, 1.04, 1.45,
                                            1.38, 1.91, 1.64, 0.73, 1.46};
const std::vector<double> kPermeabilityY = {1.15, 0.88, 0.90, 0.74, 1.21};

// Hollander & Wolfe (1973), p. 29, depression scale (the paired example of R's ?wilcox.test),
// here as two independent samples: y holds two pairs of ties (1.06 and 1.29)
const std::vector<double> kDepressionX = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
const std::vector<double> kDepressionY = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};

TEST(StatisticsTest, RankSumMatchesTextbookExactValue) {
  RankSumResult r = wilcoxon_rank_sum(kPermeabilityX, kPermeabilityY);
  EXPECT_TRUE(r.exact);
  EXPECT_FALSE(r.ties);
  EXPECT_EQ(r.n_a, 10u);
  EXPECT_EQ(r.n_b, 5u);
  EXPECT_DOUBLE_EQ(r.w, 90);
  EXPECT_DOUBLE_EQ(r.u, 35);  // R's W
  EXPECT_EQ(r.z, 0);
  EXPECT_NEAR(r.p, 764.0 / 3003.0, 1e-12);
  EXPECT_NEAR(r.p / 2, 0.1272, 5e-5);  // R's one-sided value
}

TEST(StatisticsTest, RankSumExactAtCompleteSeparation) {
  // U = 0 is the one most extreme of the C(6, 3) = 20 splits
  RankSumResult small = wilcoxon_rank_sum({1, 2, 3}, {4, 5, 6});
  EXPECT_TRUE(small.exact);
  EXPECT_DOUBLE_EQ(small.u, 0);
  EXPECT_NEAR(small.p, 0.1, 1e-14);
  // the largest exact case: p = 2 / C(100, 50), C(100, 50) = 100891344545564193334812497256
  std::vector<double> a, b;
  for (int i = 0; i < 50; ++i) {
    a.push_back(i);
    b.push_back(50 + i);
  }
  RankSumResult big = wilcoxon_rank_sum(a, b);
  EXPECT_TRUE(big.exact);
  EXPECT_NEAR(big.p / (2 / 100891344545564193334812497256.0), 1, 1e-9);
  // one more value in b leaves the exact range
  b.push_back(100);
  RankSumResult normal = wilcoxon_rank_sum(a, b);
  EXPECT_FALSE(normal.exact);
  EXPECT_LT(normal.z, -8);
}

TEST(StatisticsTest, RankSumWithTiesUsesTieCorrectedNormalApproximation) {
  // U = 58 against a mean of 40.5; the tie-corrected variance 9 * 9 / 12 * (19 - 12 / 306) =
  // 8703 / 68 equals the permutation variance of U over all C(18, 9) splits (checked by
  // enumeration), z = (58 - 40.5 - 0.5) / sqrt(8703 / 68), p = erfc(z / sqrt(2))
  RankSumResult r = wilcoxon_rank_sum(kDepressionX, kDepressionY);
  EXPECT_FALSE(r.exact);
  EXPECT_TRUE(r.ties);
  EXPECT_DOUBLE_EQ(r.w, 103);
  EXPECT_DOUBLE_EQ(r.u, 58);
  EXPECT_NEAR(r.z, 17 / std::sqrt(8703.0 / 68.0), 1e-12);
  EXPECT_NEAR(r.z, 1.502688234205555, 1e-12);
  EXPECT_NEAR(r.p, 0.13291945818531886, 1e-12);
}

TEST(StatisticsTest, RankSumIsSymmetricInItsSamples) {
  for (bool ties : {false, true}) {
    const auto& a = ties ? kDepressionX : kPermeabilityX;
    const auto& b = ties ? kDepressionY : kPermeabilityY;
    RankSumResult ab = wilcoxon_rank_sum(a, b);
    RankSumResult ba = wilcoxon_rank_sum(b, a);
    EXPECT_NEAR(ab.p, ba.p, 1e-14);
    EXPECT_EQ(ab.exact, ba.exact);
    EXPECT_DOUBLE_EQ(ab.z, -ba.z);
    EXPECT_DOUBLE_EQ(ab.u + ba.u, static_cast<double>(a.size() * b.size()));
    double n = static_cast<double>(a.size() + b.size());
    EXPECT_DOUBLE_EQ(ab.w + ba.w, n * (n + 1) / 2);
  }
}

TEST(StatisticsTest, RankSumOfEqualSamplesGivesOne) {
  RankSumResult r = wilcoxon_rank_sum({2, 2, 2}, {2, 2});
  EXPECT_TRUE(r.ties);
  EXPECT_EQ(r.z, 0);
  EXPECT_EQ(r.p, 1);
  // u at the mean: the continuity correction does not push z past 0
  RankSumResult mid = wilcoxon_rank_sum({1, 3}, {2, 3});  // u = 1.5, mean 2
  EXPECT_EQ(mid.z, 0);
  EXPECT_EQ(mid.p, 1);
}

TEST(StatisticsTest, RankSumRejectsEmptyAndNaNSamples) {
  EXPECT_THROW(wilcoxon_rank_sum({}, {1.0}), std::invalid_argument);
  EXPECT_THROW(wilcoxon_rank_sum({1.0}, {}), std::invalid_argument);
  EXPECT_THROW(wilcoxon_rank_sum({1.0, kNaN}, {2.0}), std::invalid_argument);
  EXPECT_THROW(wilcoxon_rank_sum({1.0}, {kNaN}), std::invalid_argument);
}

TEST(StatisticsTest, HolmBonferroniMatchesTextbookExample) {
  // sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2, 1 = 0.02, 0.03, 0.06, 0.04 -> running max
  std::vector<double> adjusted = holm_bonferroni({0.01, 0.04, 0.03, 0.005});
  ASSERT_EQ(adjusted.size(), 4u);
  EXPECT_NEAR(adjusted[0], 0.03, 1e-15);
  EXPECT_NEAR(adjusted[1], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[2], 0.06, 1e-15);
  EXPECT_NEAR(adjusted[3], 0.02, 1e-15);
}

TEST(StatisticsTest, HolmBonferroniCapsAtOneAndRejectsBadInput) {
  std::vector<double> adjusted = holm_bonferroni({0.6, 0.2, 0.9});
  EXPECT_DOUBLE_EQ(adjusted[0], 1);  // 2 * 0.6
  EXPECT_NEAR(adjusted[1], 0.6, 1e-15);
  EXPECT_DOUBLE_EQ(adjusted[2], 1);
  EXPECT_TRUE(holm_bonferroni({}).empty());
  EXPECT_THROW(holm_bonferroni({0.1, kNaN}), std::invalid_argument);
  EXPECT_THROW(holm_bonferroni({1.5}), std::invalid_argument);
  EXPECT_THROW(holm_bonferroni({-0.1}), std::invalid_argument);
}

TEST(StatisticsTest, MedianAndQuartilesMatchNumpyLinear) {
  // np.percentile([7, 1, 3, 5], [25, 50, 75]) = [2.5, 4, 5.5]
  EXPECT_DOUBLE_EQ(median({7, 1, 3, 5}), 4);
  std::array<double, 2> q = interquartile_range({7, 1, 3, 5});
  EXPECT_DOUBLE_EQ(q[0], 2.5);
  EXPECT_DOUBLE_EQ(q[1], 5.5);
  // numpy's percentile documentation array [[10, 7, 4], [3, 2, 1]] flattened: median 3.5,
  // np.percentile(a, [25, 75]) = [2.25, 6.25]
  EXPECT_DOUBLE_EQ(median({10, 7, 4, 3, 2, 1}), 3.5);
  q = interquartile_range({10, 7, 4, 3, 2, 1});
  EXPECT_DOUBLE_EQ(q[0], 2.25);
  EXPECT_DOUBLE_EQ(q[1], 6.25);
  // odd count: the quartiles fall on order statistics
  EXPECT_DOUBLE_EQ(median({5, 4, 3, 2, 1}), 3);
  q = interquartile_range({5, 4, 3, 2, 1});
  EXPECT_DOUBLE_EQ(q[0], 2);
  EXPECT_DOUBLE_EQ(q[1], 4);
  q = interquartile_range({42});
  EXPECT_DOUBLE_EQ(q[0], 42);
  EXPECT_DOUBLE_EQ(q[1], 42);
}

TEST(StatisticsTest, MedianAndQuartilesOfEmptyOrNaNAreNaN) {
  EXPECT_TRUE(std::isnan(median({})));
  EXPECT_TRUE(std::isnan(median({1, kNaN})));
  std::array<double, 2> q = interquartile_range({});
  EXPECT_TRUE(std::isnan(q[0]) && std::isnan(q[1]));
  q = interquartile_range({kNaN, 2});
  EXPECT_TRUE(std::isnan(q[0]) && std::isnan(q[1]));
}

TEST(StatisticsTest, NormalQuantileInvertsTheNormalLaw) {
  EXPECT_NEAR(normal_quantile(0.975), 1.959963985, 1e-9);
  EXPECT_NEAR(normal_quantile(0.8), 0.841621234, 1e-9);
  EXPECT_NEAR(normal_quantile(0.5), 0, 1e-12);
  EXPECT_NEAR(normal_quantile(1e-6), -4.753424309, 1e-8);
  EXPECT_DOUBLE_EQ(normal_quantile(0.1), -normal_quantile(0.9));
  for (double bad : {0.0, 1.0, -0.5, std::nan("")})
    EXPECT_THROW(normal_quantile(bad), std::invalid_argument) << bad;
}

TEST(StatisticsTest, SeedsForPowerFollowNoethersApproximation) {
  // (1.959964 + 0.841621)^2 / (6 * 0.25^2) = 20.93: 21 seeds a variant at A = 0.75
  EXPECT_EQ(rank_sum_seeds_for_power(0.75, 0.05, 0.8), 21);
  // a stricter level or a smaller effect asks more; no effect the claimed way asks none
  EXPECT_GT(rank_sum_seeds_for_power(0.75, 0.002, 0.8), 21);
  EXPECT_GT(rank_sum_seeds_for_power(0.6, 0.05, 0.8), 100);
  EXPECT_EQ(rank_sum_seeds_for_power(0.5, 0.05, 0.8), 0);
  EXPECT_EQ(rank_sum_seeds_for_power(0.2, 0.05, 0.8), 0);
  EXPECT_EQ(rank_sum_seeds_for_power(1.0, 0.05, 0.8), 6);  // 7.85 / 1.5 = 5.23
  EXPECT_EQ(rank_sum_seeds_for_power(0.5 + 1e-12, 0.05, 0.8), std::numeric_limits<int>::max());
  EXPECT_THROW(rank_sum_seeds_for_power(0.7, 0.0, 0.8), std::invalid_argument);
  EXPECT_THROW(rank_sum_seeds_for_power(0.7, 0.05, 1.0), std::invalid_argument);
  EXPECT_THROW(rank_sum_seeds_for_power(std::nan(""), 0.05, 0.8), std::invalid_argument);
}

}  // namespace
}  // namespace ruda
