#include "tasks/analysis/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace ruda {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// the largest sample size for which the exact null distribution is used (as R's wilcox.test,
// which uses n < 50); beyond it the normal approximation is accurate and the table grows as n^4
constexpr std::size_t kExactLimit = 50;

bool has_nan(const std::vector<double>& v) {
  return std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); });
}

// P(U = k) for k = 0 .. m n under the null hypothesis, U counting the pairs where a beats b.
// the largest of i + j values comes from a with probability i / (i + j) and then beats all j
// values of b, so P_ij(k) = i / (i + j) P_(i-1)j(k - j) + j / (i + j) P_i(j-1)(k); only sums of
// positive terms, hence no cancellation even where the counts reach C(100, 50) ~ 1e29
std::vector<double> u_null_distribution(std::size_t m, std::size_t n) {
  std::vector<std::vector<double>> row(n + 1, std::vector<double>(m * n + 1, 0.0));
  for (auto& r : row) r[0] = 1;  // i = 0: U is 0
  for (std::size_t i = 1; i <= m; ++i) {
    for (std::size_t j = 1; j <= n; ++j) {
      double from_a = static_cast<double>(i) / static_cast<double>(i + j);
      double from_b = 1 - from_a;
      // downwards, so that row[j][k - j] still holds the (i - 1) values
      for (std::size_t k = i * j + 1; k-- > 0;) {
        row[j][k] = (k >= j ? from_a * row[j][k - j] : 0.0) + from_b * row[j - 1][k];
      }
    }
  }
  return row[n];
}

}  // namespace

RankSumResult wilcoxon_rank_sum(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || b.empty()) throw std::invalid_argument("rank-sum test: a sample is empty");
  if (has_nan(a) || has_nan(b)) throw std::invalid_argument("rank-sum test: a sample holds NaN");
  RankSumResult r;
  r.n_a = a.size();
  r.n_b = b.size();
  const std::size_t n = r.n_a + r.n_b;
  std::vector<double> all(a);
  all.insert(all.end(), b.begin(), b.end());
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return all[x] < all[y]; });
  // average ranks over each run of equal values; sum(t^3 - t) feeds the variance correction
  double tie_sum = 0;
  for (std::size_t i = 0; i < n;) {
    std::size_t j = i;
    while (j + 1 < n && all[order[j + 1]] == all[order[i]]) ++j;
    double rank = (static_cast<double>(i + j) + 2) / 2;
    for (std::size_t k = i; k <= j; ++k) {
      if (order[k] < r.n_a) r.w += rank;
    }
    double t = static_cast<double>(j - i + 1);
    tie_sum += t * t * t - t;
    i = j + 1;
  }
  r.ties = tie_sum > 0;
  const double na = static_cast<double>(r.n_a), nb = static_cast<double>(r.n_b);
  r.u = r.w - na * (na + 1) / 2;
  if (!r.ties && r.n_a <= kExactLimit && r.n_b <= kExactLimit) {
    r.exact = true;
    std::vector<double> dist = u_null_distribution(r.n_a, r.n_b);
    // without ties w, hence u, is a whole number
    std::size_t ku = static_cast<std::size_t>(std::llround(r.u));
    double below = std::accumulate(dist.begin(), dist.begin() + ku + 1, 0.0);
    double above = std::accumulate(dist.begin() + ku, dist.end(), 0.0);
    r.p = std::min(1.0, 2 * std::min(below, above));
    return r;
  }
  const double nd = static_cast<double>(n);
  const double var = na * nb / 12 * ((nd + 1) - tie_sum / (nd * (nd - 1)));
  if (!(var > 0)) return r;  // every value equal: no evidence either way, z = 0 and p = 1
  // the continuity correction moves u towards the mean but never past it
  double d = r.u - na * nb / 2;
  double excess = std::max(0.0, std::abs(d) - 0.5);
  r.z = (d < 0 ? -excess : excess) / std::sqrt(var);
  r.p = std::min(1.0, std::erfc(std::abs(r.z) / std::sqrt(2.0)));
  return r;
}

std::vector<double> holm_bonferroni(const std::vector<double>& p) {
  for (double x : p) {
    if (!(x >= 0 && x <= 1)) throw std::invalid_argument("Holm-Bonferroni: p outside [0, 1]");
  }
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return p[x] < p[y]; });
  std::vector<double> adjusted(m);
  // the i-th smallest is multiplied by the m - i hypotheses left; the running maximum keeps the
  // adjusted values in the order of the raw ones
  double running = 0;
  for (std::size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - i) * p[order[i]]));
    adjusted[order[i]] = running;
  }
  return adjusted;
}

std::array<double, 2> interquartile_range(std::vector<double> v) {
  if (has_nan(v)) return {kNaN, kNaN};
  std::sort(v.begin(), v.end());
  return {quantile_of_sorted(v, 0.25), quantile_of_sorted(v, 0.75)};
}

double normal_quantile(double p) {
  if (!(p > 0 && p < 1)) throw std::invalid_argument("a normal quantile needs p in (0, 1)");
  // bisection on Phi(x) = erfc(-x / sqrt 2) / 2: Phi is monotone, and 200 halvings of
  // [-40, 40] reach the doubles' resolution
  double lo = -40, hi = 40;
  for (int i = 0; i < 200 && hi - lo > 0; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

int rank_sum_seeds_for_power(double effect, double alpha, double power) {
  if (!(alpha > 0 && alpha < 1) || !(power > 0 && power < 1) || !(effect >= 0 && effect <= 1))
    throw std::invalid_argument("seeds for power need alpha and power in (0, 1), A in [0, 1]");
  if (effect <= 0.5) return 0;
  const double z = normal_quantile(1 - alpha / 2) + normal_quantile(power);
  const double n = std::ceil(z * z / (6 * (effect - 0.5) * (effect - 0.5)) - 1e-9);
  return n < std::numeric_limits<int>::max() ? static_cast<int>(n)
                                             : std::numeric_limits<int>::max();
}

}  // namespace ruda
