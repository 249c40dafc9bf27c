// Small nonparametric statistics over samples of doubles: rank-sum test, Holm correction,
// median and quartiles, and the rank-sum test's sample size for a given power.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "engine/util/quantiles.h"

namespace ruda {

// the outcome of a two-sided Wilcoxon rank-sum (Mann-Whitney) test of a against b
struct RankSumResult {
  double w = 0;  // rank sum of sample a (average ranks for ties)
  double u = 0;  // Mann-Whitney U of a = w - n_a (n_a + 1) / 2
  double z =
      0;  // normal-approximation z (continuity-corrected, > 0 when a is larger); 0 when exact
  double p = 1;  // two-sided p-value
  bool exact =
      false;  // p from the exact null distribution of U rather than the normal approximation
  std::size_t n_a = 0, n_b = 0;
  bool ties = false;  // some value occurs more than once in a and b together
};

// two-sided rank-sum test: exact p when there are no ties and n_a, n_b <= 50, else the normal
// approximation with tie-corrected variance and continuity correction 0.5; throws
// std::invalid_argument when a or b is empty or holds NaN
RankSumResult wilcoxon_rank_sum(const std::vector<double>& a, const std::vector<double>& b);

// Holm's step-down adjusted p-values, monotone and capped at 1, in the input order; throws
// std::invalid_argument for a p outside [0, 1] or NaN
std::vector<double> holm_bonferroni(const std::vector<double>& p);

// the 25th and 75th percentiles of v (engine/util/quantiles.h, which also gives the median);
// NaN when v is empty or holds NaN
std::array<double, 2> interquartile_range(std::vector<double> v);

// the standard normal distribution's quantile: x with Phi(x) = p; throws std::invalid_argument
// for p outside (0, 1)
double normal_quantile(double p);

// seeds a variant (equal groups) with which a two-sided rank-sum test at level alpha detects
// an effect A = P(a run of the greater variant beats one of the lesser) with the given power:
// Noether's (1987) approximation n = (z_{1-alpha/2} + z_power)^2 / (6 (A - 1/2)^2), rounded
// up. An approximation from the normal law of U: it asks too many seeds when A is near 1,
// where the exact test is stronger. 0 when A <= 1/2 (no effect the claimed way); throws
// std::invalid_argument for alpha or power outside (0, 1) or A outside [0, 1]
int rank_sum_seeds_for_power(double effect, double alpha, double power);

}  // namespace ruda
