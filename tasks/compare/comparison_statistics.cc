#include "tasks/compare/comparison_statistics.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include "engine/bench/throughput.h"
#include "engine/orientation.h"
#include "engine/util/kolmogorov_smirnov.h"
#include "engine/util/quantiles.h"
#include "tasks/hexapod/downstream_task.h"
#include "tasks/hexapod/hand_coded_grids.h"

namespace ruda {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kHalfRollBins = 50;  // per side of the (yaw, roll) grid over [-pi, pi]^2

// the bin of x in [lo, hi] split into n, or -1 outside
long bin(double x, double lo, double hi, int n) {
  if (!(x >= lo && x <= hi)) return -1;
  return std::min<long>(n - 1, static_cast<long>((x - lo) / (hi - lo) * n));
}

double distance_from_start(const EvaluationResult& r) {
  return std::hypot(r.final_pose_initial.x, r.final_pose_initial.y);
}

double mean_duty(const EvaluationResult& r) {
  double s = 0;
  for (double d : r.duty_factor) s += d;
  return s / kLegs;
}

Distribution distribution_of(const std::vector<EvaluationResult>& results) {
  Distribution d;
  std::array<std::set<long>, 3> cells;
  double sx = 0, sy = 0, sxx = 0, syy = 0;
  for (const auto& r : results) {
    if (!r.valid()) continue;
    ++d.valid;
    const double x = r.final_pose.x, y = r.final_pose.y;
    sx += x;
    sy += y;
    sxx += x * x;
    syy += y * y;
    d.mean_distance += distance_from_start(r);
    d.mean_duty += mean_duty(r);
    d.airborne += r.airborne;
    d.max_joint_speed = std::max(d.max_joint_speed, r.max_joint_speed);
    d.max_joint_torque = std::max(d.max_joint_torque, r.max_joint_torque);
    const auto c = descriptor_cells(r);
    for (int t = 0; t < 3; ++t) {
      if (c[t] >= 0) cells[t].insert(c[t]);
    }
  }
  if (d.valid) {
    const double n = d.valid;
    d.mean_x = sx / n;
    d.mean_y = sy / n;
    d.std_x = std::sqrt(std::max(0.0, sxx / n - d.mean_x * d.mean_x));
    d.std_y = std::sqrt(std::max(0.0, syy / n - d.mean_y * d.mean_y));
    d.mean_distance /= n;
    d.mean_duty /= n;
    d.airborne /= n;
  }
  for (int t = 0; t < 3; ++t) d.cells[t] = static_cast<int>(cells[t].size());
  return d;
}

std::set<long> cells_of(const std::vector<EvaluationResult>& results, int task) {
  std::set<long> s;
  for (const auto& r : results) {
    if (!r.valid()) continue;
    const long c = descriptor_cells(r)[task];
    if (c >= 0) s.insert(c);
  }
  return s;
}

}  // namespace

std::array<long, 3> descriptor_cells(const EvaluationResult& r) {
  std::array<long, 3> cells{};
  // navigation: the container score's grid
  cells[0] = navigation_grid_cell(r.final_pose_initial.x, r.final_pose_initial.y);
  // forward: the Duty-Factor grid, each leg at its nearest level (the QD variants' grid)
  cells[1] = grid_cell(r.duty_factor);
  // halfroll
  const long y = bin(r.final_pose.yaw, -kPi, kPi, kHalfRollBins);
  const long x = bin(r.final_pose.roll, -kPi, kPi, kHalfRollBins);
  cells[2] = y < 0 || x < 0 ? -1 : y * kHalfRollBins + x;
  return cells;
}

ControllerComparison compare_controller(const EvaluationResult& a, const EvaluationResult& b) {
  ControllerComparison c;
  c.index = a.index;
  c.both_valid = a.valid() && b.valid();
  if (!c.both_valid) return c;
  c.dx = b.final_pose.x - a.final_pose.x;
  c.dy = b.final_pose.y - a.final_pose.y;
  c.dyaw = wrap_angle(b.final_pose.yaw - a.final_pose.yaw);
  c.final_distance = std::hypot(c.dx, c.dy);
  // torso x y z are streams 12, 13, 14
  double sum = 0;
  for (int t = 0; t < kSamples; ++t) {
    double d2 = 0;
    for (int k = 12; k < 15; ++k) {
      const double d = b.streams[k * kSamples + t] - a.streams[k * kSamples + t];
      d2 += d * d;
    }
    sum += d2;
  }
  c.trajectory_rms = std::sqrt(sum / kSamples);
  for (int l = 0; l < kLegs; ++l)
    c.duty_difference += std::abs(b.duty_factor[l] - a.duty_factor[l]);
  c.duty_difference /= kLegs;
  const auto ca = descriptor_cells(a), cb = descriptor_cells(b);
  for (int t = 0; t < 3; ++t) c.same_cell[t] = ca[t] >= 0 && ca[t] == cb[t];
  return c;
}

DistanceRatio distance_ratio(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("distance ratio of unpaired sets");
  DistanceRatio r;
  r.controllers = static_cast<int>(a.size());
  if (a.empty()) return r;
  const double n = a.size();
  double sa = 0, sb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    sa += a[i];
    sb += b[i];
  }
  if (!(sb > 0)) return r;
  r.ratio = sa / sb;
  double residuals = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double e = a[i] - r.ratio * b[i];
    residuals += e * e;
  }
  const double se = a.size() > 1 ? std::sqrt(residuals / (n * (n - 1))) / (sb / n) : 0;
  r.lo = r.ratio - 1.959964 * se;
  r.hi = r.ratio + 1.959964 * se;
  return r;
}

SetComparison compare_sets(const std::vector<EvaluationResult>& a,
                           const std::vector<EvaluationResult>& b) {
  if (a.size() != b.size()) throw std::invalid_argument("result sets of different sizes");
  SetComparison s;
  std::vector<double> distance, rms, duty, from_start_a, from_start_b;
  std::array<int, 3> same{};
  for (std::size_t i = 0; i < a.size(); ++i) {
    s.controllers.push_back(compare_controller(a[i], b[i]));
    const auto& c = s.controllers.back();
    if (!c.both_valid) continue;
    distance.push_back(c.final_distance);
    from_start_a.push_back(distance_from_start(a[i]));
    from_start_b.push_back(distance_from_start(b[i]));
    rms.push_back(c.trajectory_rms);
    duty.push_back(c.duty_difference);
    for (int t = 0; t < 3; ++t) same[t] += c.same_cell[t];
  }
  s.distance = distance_ratio(from_start_a, from_start_b);
  s.median_final_distance = median(distance);
  s.median_trajectory_rms = median(rms);
  s.median_duty_difference = median(duty);
  for (int t = 0; t < 3; ++t) {
    s.same_cell_fraction[t] = distance.empty() ? 0 : same[t] / double(distance.size());
  }
  s.a = distribution_of(a);
  s.b = distribution_of(b);
  for (int t = 0; t < 3; ++t) {
    const auto ca = cells_of(a, t), cb = cells_of(b, t);
    std::size_t both = 0;
    for (long c : ca) both += cb.count(c);
    const std::size_t either = ca.size() + cb.size() - both;
    s.overlap.cell_jaccard[t] = either ? double(both) / either : 1.0;
  }
  auto column = [](const std::vector<EvaluationResult>& rs, auto f) {
    std::vector<double> v;
    for (const auto& r : rs) {
      if (r.valid()) v.push_back(f(r));
    }
    return v;
  };
  auto fx = [](const EvaluationResult& r) { return r.final_pose.x; };
  auto fy = [](const EvaluationResult& r) { return r.final_pose.y; };
  s.overlap.ks_final_x = ks_statistic(column(a, fx), column(b, fx));
  s.overlap.ks_final_y = ks_statistic(column(a, fy), column(b, fy));
  s.overlap.ks_duty = ks_statistic(column(a, mean_duty), column(b, mean_duty));
  const std::size_t na = s.a.valid, nb = s.b.valid;
  s.overlap.ks_final_x_p = ks_p_value(s.overlap.ks_final_x, na, nb);
  s.overlap.ks_final_y_p = ks_p_value(s.overlap.ks_final_y, na, nb);
  s.overlap.ks_duty_p = ks_p_value(s.overlap.ks_duty, na, nb);
  s.overlap.ks_critical = ks_critical_value(na, nb);
  return s;
}

nlohmann::json to_json(const SetComparison& c) {
  auto dist = [](const Distribution& d) {
    nlohmann::json cells;
    for (int t = 0; t < 3; ++t) cells[kGridTasks[t]] = d.cells[t];
    return nlohmann::json{{"valid", d.valid},
                          {"mean_x", d.mean_x},
                          {"mean_y", d.mean_y},
                          {"std_x", d.std_x},
                          {"std_y", d.std_y},
                          {"mean_distance", d.mean_distance},
                          {"mean_duty_factor", d.mean_duty},
                          {"airborne", d.airborne},
                          {"max_joint_speed", d.max_joint_speed},
                          {"max_joint_torque", d.max_joint_torque},
                          {"cells", cells}};
  };
  nlohmann::json jaccard, same;
  for (int t = 0; t < 3; ++t) {
    jaccard[kGridTasks[t]] = c.overlap.cell_jaccard[t];
    same[kGridTasks[t]] = c.same_cell_fraction[t];
  }
  return {{"median_final_distance", c.median_final_distance},
          {"median_trajectory_rms", c.median_trajectory_rms},
          {"median_duty_difference", c.median_duty_difference},
          {"same_cell_fraction", same},
          {"cell_jaccard", jaccard},
          {"ks_final_x", c.overlap.ks_final_x},
          {"ks_final_y", c.overlap.ks_final_y},
          {"ks_mean_duty_factor", c.overlap.ks_duty},
          {"ks_final_x_p", c.overlap.ks_final_x_p},
          {"ks_final_y_p", c.overlap.ks_final_y_p},
          {"ks_mean_duty_factor_p", c.overlap.ks_duty_p},
          {"ks_critical_5pct", c.overlap.ks_critical},
          {"distance_ratio",
           {{"controllers", c.distance.controllers},
            {"ratio", c.distance.ratio},
            {"ci95", {c.distance.lo, c.distance.hi}}}},
          {"a", dist(c.a)},
          {"b", dist(c.b)}};
}

}  // namespace ruda
