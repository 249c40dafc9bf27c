#include "qd/variation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ruda {
namespace {

TEST(VariationTest, PolynomialMutationStaysWithinBounds) {
  MutationConfig c;
  Rng rng(1);
  for (int trial = 0; trial < 200; ++trial) {
    Genome g(308, trial % 2 ? c.upper : c.lower);
    polynomial_mutation(g, c, rng);
    for (double v : g) {
      EXPECT_GE(v, c.lower);
      EXPECT_LE(v, c.upper);
    }
  }
}

TEST(VariationTest, PolynomialMutationHasTheRightRateAndSpread) {
  // genes at the centre: clipping needs |delta| > 0.5, probability 0.5^11
  MutationConfig c;
  Rng rng(2);
  long mutated = 0, total = 0;
  double abs_change = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Genome g(308, 0.0);
    polynomial_mutation(g, c, rng);
    for (double v : g) {
      ++total;
      if (v != 0.0) {
        ++mutated;
        abs_change += std::abs(v);
      }
    }
  }
  EXPECT_NEAR(static_cast<double>(mutated) / total, c.rate, 0.01);
  // E|delta| = 1 / (eta + 2); the change is delta (upper - lower)
  EXPECT_NEAR(abs_change / mutated, (c.upper - c.lower) / (c.eta + 2), 0.005);
}

TEST(VariationTest, SelectionIsUniformWithReplacementAndReproducible) {
  Rng a(5), b(5);
  auto s1 = select_uniform(10, 20000, a);
  auto s2 = select_uniform(10, 20000, b);
  EXPECT_EQ(s1, s2);
  std::vector<int> counts(10, 0);
  for (auto s : s1) {
    ASSERT_LT(s, 10u);
    ++counts[s];
  }
  for (int n : counts) EXPECT_NEAR(n, 2000, 200);
}

TEST(VariationTest, RandomGenomesFillTheBounds) {
  MutationConfig c;
  Rng rng(9);
  Genome g = uniform_genome(1000, c, rng);
  double lo = 1, hi = -1;
  for (double v : g) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  EXPECT_LT(lo, -0.98);
  EXPECT_GT(hi, 0.98);
}

TEST(RngTest, StateRoundTripsAndBelowIsInRange) {
  Rng a(11);
  a.uniform();
  Rng b(0);
  b.set_state(a.state());
  EXPECT_EQ(a.bits(), b.bits());
  for (int i = 0; i < 1000; ++i) EXPECT_LT(a.below(7), 7u);
}

}  // namespace
}  // namespace ruda
