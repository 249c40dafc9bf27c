#include "tasks/hexapod/downstream_task.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <set>

namespace ruda {

std::vector<std::size_t> RankingTask::solve(const Archive& archive, Rng&) const {
  std::vector<std::size_t> slots(archive.size());
  std::iota(slots.begin(), slots.end(), 0);
  const std::size_t k = std::min<std::size_t>(count_, slots.size());
  // ties broken by slot, so the choice is deterministic
  std::partial_sort(slots.begin(), slots.begin() + k, slots.end(),
                    [&](std::size_t a, std::size_t b) {
                      const double sa = score_(archive.elite(a)), sb = score_(archive.elite(b));
                      return sa > sb || (sa == sb && a < b);
                    });
  slots.resize(k);
  return slots;
}

double RankingTask::task_score(const Archive& archive) const {
  double best = -std::numeric_limits<double>::infinity();
  for (const auto& e : archive.elites()) best = std::max(best, score_(e));
  return archive.empty() ? std::numeric_limits<double>::quiet_NaN() : best;
}

double RankingTask::container_score(const Archive& archive) const {
  double sum = 0;
  for (const auto& e : archive.elites()) sum += score_(e);
  return archive.empty() ? std::numeric_limits<double>::quiet_NaN() : sum / archive.size();
}

Displacement compose(const Displacement& p, const Displacement& d) {
  const double c = std::cos(p.yaw), s = std::sin(p.yaw);
  return {p.x + c * d.x - s * d.y, p.y + s * d.x + c * d.y, p.yaw + d.yaw};
}

NavigationOutcome NavigationTask::navigate(const Archive& archive, Displacement pose, double gx,
                                           double gy) const {
  NavigationOutcome out;
  auto distance = [&](const Displacement& p) { return std::hypot(p.x - gx, p.y - gy); };
  double current = distance(pose);
  while (current > config_.tolerance &&
         static_cast<int>(out.actions.size()) < config_.max_actions && !archive.empty()) {
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    Displacement best_pose;
    for (std::size_t i = 0; i < archive.size(); ++i) {
      Displacement next = compose(pose, displacement(archive.elite(i)));
      const double dist = distance(next);
      if (dist < best_distance) {
        best_distance = dist;
        best = i;
        best_pose = next;
      }
    }
    if (best_distance >= current) break;  // stuck: no elite brings the robot closer
    out.actions.push_back(best);
    pose = best_pose;
    current = best_distance;
  }
  out.reached = current <= config_.tolerance;
  out.final_distance = current;
  out.x = pose.x;
  out.y = pose.y;
  out.yaw = pose.yaw;
  return out;
}

std::vector<std::size_t> NavigationTask::solve(const Archive& archive, Rng& rng) const {
  const double heading = rng.uniform(-std::numbers::pi, std::numbers::pi);
  const double gx = config_.solver_goal_distance * std::cos(heading);
  const double gy = config_.solver_goal_distance * std::sin(heading);
  return navigate(archive, {}, gx, gy).actions;
}

std::vector<std::pair<double, double>> NavigationTask::fixed_goals() const {
  constexpr double kGoldenAngle = 2.39996322972865332;
  std::vector<std::pair<double, double>> goals;
  double x = 0, y = 0;
  for (int k = 0; k < config_.goals; ++k) {
    x += config_.goal_spacing * std::cos(k * kGoldenAngle);
    y += config_.goal_spacing * std::sin(k * kGoldenAngle);
    goals.emplace_back(x, y);
  }
  return goals;
}

double NavigationTask::task_score(const Archive& archive) const {
  // reset-free: each goal is reached from where the robot stopped for the previous one
  Displacement pose;
  double actions = 0;
  for (const auto& [gx, gy] : fixed_goals()) {
    NavigationOutcome o = navigate(archive, pose, gx, gy);
    actions += o.reached ? static_cast<double>(o.actions.size()) : config_.max_actions;
    pose = {o.x, o.y, o.yaw};
  }
  return -actions / config_.goals;
}

int navigation_grid_cell(double x, double y, const NavigationConfig& config) {
  const int n = config.grid_cells;
  const double w = config.grid_half_width, cell = 2 * w / n;
  if (!(x >= -w && x <= w && y >= -w && y <= w)) return -1;  // NaN is outside too
  const int i = std::min(n - 1, static_cast<int>((x + w) / cell));
  const int j = std::min(n - 1, static_cast<int>((y + w) / cell));
  return i * n + j;
}

double NavigationTask::container_score(const Archive& archive) const {
  std::set<int> cells;
  for (const auto& e : archive.elites()) {
    const int c = navigation_grid_cell(final_x(e), final_y(e), config_);
    if (c >= 0) cells.insert(c);
  }
  return static_cast<double>(cells.size());
}

std::unique_ptr<DownstreamTask> make_downstream_task(TaskKind task) {
  switch (task) {
    case TaskKind::kNavigation:
      return std::make_unique<NavigationTask>();
    case TaskKind::kForward:
    case TaskKind::kHalfRoll:
      return std::make_unique<RankingTask>(
          [task](const Individual& i) { return elite_task_score(task, i); }, 10);
  }
  throw std::invalid_argument("unknown task");
}

double elite_task_score(TaskKind task, const Individual& i) {
  switch (task) {
    case TaskKind::kNavigation:
      return std::hypot(displacement(i).x, displacement(i).y);
    case TaskKind::kForward:
      return final_x(i);
    case TaskKind::kHalfRoll:
      return -std::abs(final_pitch(i) + std::numbers::pi / 2);
  }
  throw std::invalid_argument("unknown task");
}

}  // namespace ruda
