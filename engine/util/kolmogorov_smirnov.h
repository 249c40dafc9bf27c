// The two-sample Kolmogorov-Smirnov test, one definition for every report: the statistic, its
// p-value and its critical value from Kolmogorov's limiting distribution (as R's ks.test computes
// them for large samples; the p-value is conservative when values tie).
#pragma once

#include <cstddef>
#include <vector>

namespace ruda {

// the largest gap between the two empirical CDFs; 0 when either sample is empty
double ks_statistic(std::vector<double> a, std::vector<double> b);

// the two-sided p-value of statistic d between samples of sizes n and m: Q(d sqrt(nm / (n + m)))
// with Q(t) = 2 sum_k (-1)^(k-1) exp(-2 k^2 t^2); 1 when either sample is empty
double ks_p_value(double d, std::size_t n, std::size_t m);

// the statistic above which samples of sizes n and m differ at level alpha in (0, 1):
// sqrt(-ln(alpha / 2) / 2) sqrt((n + m) / (nm)), 0.136 for 200 against 200 at 0.05
double ks_critical_value(std::size_t n, std::size_t m, double alpha = 0.05);

}  // namespace ruda
