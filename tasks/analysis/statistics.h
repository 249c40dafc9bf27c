// Small nonparametric statistics over samples of doubles: rank-sum test, Holm correction,
// median and quartiles.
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

}  // namespace ruda
