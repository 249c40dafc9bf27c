#include "engine/util/kolmogorov_smirnov.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ruda {

double ks_statistic(std::vector<double> a, std::vector<double> b) {
  if (a.empty() || b.empty()) return 0;
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::size_t i = 0, j = 0;
  double gap = 0;
  while (i < a.size() && j < b.size()) {
    // step both CDFs past every value equal to the smaller head, so that ties count once
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= x) ++i;
    while (j < b.size() && b[j] <= x) ++j;
    gap = std::max(gap, std::abs(double(i) / a.size() - double(j) / b.size()));
  }
  return gap;
}

double ks_p_value(double d, std::size_t n, std::size_t m) {
  if (n == 0 || m == 0) return 1;
  const double t = d * std::sqrt(double(n) * double(m) / double(n + m));
  // below 0.2 Q is within 1e-12 of 1, and the alternating series, whose terms start near 1
  // there, would cancel away its precision
  if (t < 0.2) return 1;
  double q = 0;
  for (int k = 1; k <= 100; ++k) {
    const double term = std::exp(-2.0 * k * k * t * t);
    q += (k % 2 ? 2 : -2) * term;
    if (term < 1e-17) break;
  }
  return std::clamp(q, 0.0, 1.0);
}

double ks_critical_value(std::size_t n, std::size_t m, double alpha) {
  if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("KS level must be in (0, 1)");
  if (n == 0 || m == 0) return 1;
  return std::sqrt(-std::log(alpha / 2) / 2) * std::sqrt(double(n + m) / (double(n) * double(m)));
}

}  // namespace ruda
