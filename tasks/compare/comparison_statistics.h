// Comparing two engines' results on the same controllers (ruda compare): per controller, over
// the set, and as numbers a report can print. Engine-agnostic: it sees only EvaluationResults.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/evaluation.h"
#include "tasks/hexapod/qd_tasks.h"

namespace ruda {

// the hand-coded descriptor's cell in each task's grid: navigation (x, y) in the initial frame on
// the container score's grid (navigation_grid_cell: 50 x 50 over [-2.2, 2.2] m); forward the
// Duty-Factor grid (hand_coded_grids.h: each leg at its nearest of 5 levels); halfroll
// (yaw, roll) on 50 x 50 over [-pi, pi]. -1 outside the grid
std::array<long, 3> descriptor_cells(const EvaluationResult& r);
inline constexpr const char* kGridTasks[3] = {"navigation", "forward", "halfroll"};

// one controller on engines a and b
struct ControllerComparison {
  std::int64_t index = 0;
  bool both_valid = false;
  double dx = 0, dy = 0, dyaw = 0;  // final pose b - a, world frame (yaw wrapped to [-pi, pi])
  double final_distance = 0;        // |(dx, dy)|
  double trajectory_rms = 0;        // RMS over the 30 samples of the torso's (x, y, z) distance, m
  double duty_difference = 0;       // mean |duty b - duty a| over the six legs
  std::array<bool, 3> same_cell{};  // per task grid (kGridTasks)
};

ControllerComparison compare_controller(const EvaluationResult& a, const EvaluationResult& b);

// one engine's results over the set (valid ones)
struct Distribution {
  int valid = 0;
  double mean_x = 0, mean_y = 0, std_x = 0, std_y = 0;  // final position, world frame
  double mean_distance = 0;                             // from the start
  double mean_duty = 0;
  double airborne = 0;  // mean fraction of steps with no tibia on the floor
  double max_joint_speed = 0, max_joint_torque = 0;  // largest over the set (rad/s, N·m)
  std::array<int, 3> cells{};                        // distinct cells filled, per task grid
};

// how two distributions overlap
struct Overlap {
  std::array<double, 3> cell_jaccard{};  // |cells a & b| / |cells a | b| per task grid
  // two-sample Kolmogorov-Smirnov statistics (engine/util/kolmogorov_smirnov.h), their p-values
  // and the 5 % critical value for the two sets' valid counts
  double ks_final_x = 0, ks_final_y = 0, ks_duty = 0;
  double ks_final_x_p = 1, ks_final_y_p = 1, ks_duty_p = 1;
  double ks_critical = 1;
};

// the ratio of a's mean distance from the start to b's, over controllers valid on both (a[i] and
// b[i] one controller's), with its 95 % confidence interval: the delta method's for a ratio of
// paired means, whose standard error is that of the residuals a_i - ratio b_i over b's mean
struct DistanceRatio {
  int controllers = 0;
  double ratio = 0, lo = 0, hi = 0;  // 0 when b's mean is 0 or no controller is valid on both
};

DistanceRatio distance_ratio(const std::vector<double>& a, const std::vector<double>& b);

struct SetComparison {
  std::vector<ControllerComparison> controllers;
  Distribution a, b;
  Overlap overlap;
  DistanceRatio distance;  // a's distance from the start over b's
  // medians over controllers valid on both
  double median_final_distance = 0, median_trajectory_rms = 0, median_duty_difference = 0;
  std::array<double, 3> same_cell_fraction{};
};

// results of the same controllers, in the same order, on two engines
SetComparison compare_sets(const std::vector<EvaluationResult>& a,
                           const std::vector<EvaluationResult>& b);

nlohmann::json to_json(const SetComparison& c);

}  // namespace ruda
