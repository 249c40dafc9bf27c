#include "engine/util/kolmogorov_smirnov.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace ruda {
namespace {

TEST(KolmogorovSmirnovTest, StatisticIsTheLargestGapBetweenTheEmpiricalCdfs) {
  // after 3: a's CDF 1, b's 1/3
  EXPECT_DOUBLE_EQ(ks_statistic({3, 1, 2}, {5, 2.5, 4}), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(ks_statistic({1, 2}, {1, 2}), 0);
  EXPECT_DOUBLE_EQ(ks_statistic({1, 2}, {3, 4}), 1);
  // a tie steps both CDFs at once: after 1, 2/3 against 1/3 (stepping one value at a time
  // would see 2/3 against 0)
  EXPECT_DOUBLE_EQ(ks_statistic({1, 1, 2}, {1, 2, 2}), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(ks_statistic({}, {1}), 0);
}

TEST(KolmogorovSmirnovTest, PValueIsKolmogorovsLimitingDistribution) {
  // 200 against 200: t = 10 d; Q(1) and Q(1.8) from the series, worked to 16 digits by hand
  EXPECT_NEAR(ks_p_value(0.1, 200, 200), 0.26999967167735456, 1e-12);
  EXPECT_NEAR(ks_p_value(0.18, 200, 200), 0.003067621347579706, 1e-12);
  // 50 against 200: t = d sqrt(40)
  EXPECT_NEAR(ks_p_value(0.5 / std::sqrt(40.0), 50, 200), 0.9639452436648751, 1e-12);
  EXPECT_DOUBLE_EQ(ks_p_value(0, 200, 200), 1);
  EXPECT_DOUBLE_EQ(ks_p_value(1, 0, 200), 1);
  EXPECT_LT(ks_p_value(1, 200, 200), 1e-80);
  // more controllers make the same gap more significant
  EXPECT_LT(ks_p_value(0.1, 1000, 1000), ks_p_value(0.1, 200, 200));
}

TEST(KolmogorovSmirnovTest, CriticalValueIsWhereThePValueReachesTheLevel) {
  EXPECT_NEAR(ks_critical_value(200, 200), 0.13581015157406195, 1e-12);
  EXPECT_NEAR(ks_critical_value(1000, 1000), 0.06073614619083052, 1e-12);
  EXPECT_NEAR(ks_p_value(ks_critical_value(200, 200), 200, 200), 0.05, 1e-5);
  EXPECT_NEAR(ks_p_value(ks_critical_value(80, 120, 0.01), 80, 120), 0.01, 1e-6);
  EXPECT_THROW(ks_critical_value(200, 200, 0), std::invalid_argument);
  EXPECT_THROW(ks_critical_value(200, 200, 1), std::invalid_argument);
}

}  // namespace
}  // namespace ruda
