#include "tasks/compare/comparison_statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "engine/util/kolmogorov_smirnov.h"
#include "tasks/hexapod/downstream_task.h"
#include "tasks/hexapod/hand_coded_grids.h"

namespace ruda {
namespace {

// a valid result ending at (x, y, yaw) with every leg's duty factor d and a straight trajectory
EvaluationResult ending_at(double x, double y, double yaw, double d, std::int64_t index = 0) {
  EvaluationResult r;
  r.index = index;
  r.status = Status::kValid;
  r.final_pose = {x, y, 0.1, 0, 0, yaw};
  r.final_pose_initial = r.final_pose;
  r.duty_factor.fill(d);
  for (int t = 0; t < kSamples; ++t) {
    const double f = (t + 1.0) / kSamples;
    r.streams[12 * kSamples + t] = f * x;
    r.streams[13 * kSamples + t] = f * y;
    r.streams[14 * kSamples + t] = 0.1;
  }
  return r;
}

TEST(EngineComparisonTest, PerControllerDifferences) {
  const auto c = compare_controller(ending_at(1, 0, 3.0, 0.5), ending_at(1, 0.3, -3.0, 0.7));
  EXPECT_TRUE(c.both_valid);
  EXPECT_DOUBLE_EQ(c.dx, 0);
  EXPECT_DOUBLE_EQ(c.dy, 0.3);
  EXPECT_NEAR(c.dyaw, 2 * M_PI - 6.0, 1e-12);  // wrapped across +-pi
  EXPECT_DOUBLE_EQ(c.final_distance, 0.3);
  // the trajectories part linearly: RMS of 0.3 t / T over the 30 samples
  double sum = 0;
  for (int t = 1; t <= kSamples; ++t) sum += std::pow(0.3 * t / kSamples, 2);
  EXPECT_NEAR(c.trajectory_rms, std::sqrt(sum / kSamples), 1e-12);
  EXPECT_NEAR(c.duty_difference, 0.2, 1e-12);
  // (1, 0) and (1, 0.3) are in different navigation cells (0.088 m wide); duty 0.5 and 0.7 in
  // different forward bins (0.2 wide)
  EXPECT_FALSE(c.same_cell[0]);
  EXPECT_FALSE(c.same_cell[1]);
  EXPECT_TRUE(
      compare_controller(ending_at(1, 0, 0, 0.5), ending_at(1.01, 0.01, 0, 0.55)).same_cell[0]);
}

TEST(EngineComparisonTest, InvalidOnEitherEngineIsLeftOutOfTheMedians) {
  EvaluationResult broken = ending_at(5, 5, 0, 0.5);
  broken.status = Status::kNumericalFailure;
  const auto s = compare_sets({ending_at(0, 0, 0, 0.5), ending_at(1, 1, 0, 0.5)},
                              {ending_at(0.1, 0, 0, 0.5), broken});
  EXPECT_FALSE(s.controllers[1].both_valid);
  EXPECT_DOUBLE_EQ(s.median_final_distance, 0.1);
  EXPECT_EQ(s.a.valid, 2);
  EXPECT_EQ(s.b.valid, 1);
}

TEST(EngineComparisonTest, DistributionsAndOverlap) {
  std::vector<EvaluationResult> a, b;
  for (int i = 0; i < 4; ++i) {
    a.push_back(ending_at(0.5 * i - 1, 0, 0, 0.5, i));
    b.push_back(ending_at(0.5 * i - 1, i < 2 ? 0 : 1.5, 0, 0.5, i));  // two land elsewhere
  }
  const auto s = compare_sets(a, b);
  EXPECT_DOUBLE_EQ(s.a.mean_x, -0.25);
  EXPECT_NEAR(s.a.std_x, std::sqrt(0.3125), 1e-12);
  EXPECT_EQ(s.a.cells[0], 4);
  EXPECT_EQ(s.b.cells[0], 4);
  EXPECT_DOUBLE_EQ(s.overlap.cell_jaccard[0], 2.0 / 6.0);
  EXPECT_DOUBLE_EQ(s.overlap.ks_final_x, 0);
  EXPECT_DOUBLE_EQ(s.overlap.ks_final_y, 0.5);
  EXPECT_DOUBLE_EQ(s.same_cell_fraction[0], 0.5);
  EXPECT_THROW(compare_sets(a, {}), std::invalid_argument);
}

// the KS p-values and critical value are those of the sets' valid counts
TEST(EngineComparisonTest, KolmogorovSmirnovPValuesAndCriticalValueOfTheValidCounts) {
  std::vector<EvaluationResult> a, b;
  for (int i = 0; i < 8; ++i) {
    a.push_back(ending_at(0.1 * i, 0, 0, 0.5, i));
    b.push_back(ending_at(0.1 * i + (i < 4 ? 0 : 1), 0, 0, 0.5, i));
  }
  b[7].status = Status::kNumericalFailure;
  const auto s = compare_sets(a, b);
  EXPECT_EQ(s.b.valid, 7);
  EXPECT_DOUBLE_EQ(s.overlap.ks_final_x,
                   ks_statistic({0, .1, .2, .3, .4, .5, .6, .7}, {0, .1, .2, .3, 1.4, 1.5, 1.6}));
  EXPECT_DOUBLE_EQ(s.overlap.ks_final_x_p, ks_p_value(s.overlap.ks_final_x, 8, 7));
  EXPECT_LT(s.overlap.ks_final_x_p, 1);
  EXPECT_DOUBLE_EQ(s.overlap.ks_final_y_p, 1);  // every y is 0
  EXPECT_DOUBLE_EQ(s.overlap.ks_critical, ks_critical_value(8, 7));
}

// MuJoCo's distance from the start over DART's, paired by controller, with its 95 % interval
TEST(EngineComparisonTest, DistanceRatioOfPairedControllersAndItsInterval) {
  // proportional pairs: the ratio is exact
  auto r = distance_ratio({1, 2, 3, 4}, {2, 4, 6, 8});
  EXPECT_EQ(r.controllers, 4);
  EXPECT_DOUBLE_EQ(r.ratio, 0.5);
  EXPECT_DOUBLE_EQ(r.lo, 0.5);
  EXPECT_DOUBLE_EQ(r.hi, 0.5);
  // ratio 1, residuals -1 and 1: standard error sqrt(2 / (2 * 1)) / 2 = 0.5
  r = distance_ratio({1, 3}, {2, 2});
  EXPECT_DOUBLE_EQ(r.ratio, 1);
  EXPECT_NEAR(r.lo, 1 - 1.959964 * 0.5, 1e-12);
  EXPECT_NEAR(r.hi, 1 + 1.959964 * 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(distance_ratio({}, {}).ratio, 0);
  EXPECT_DOUBLE_EQ(distance_ratio({1}, {0}).ratio, 0);
  EXPECT_THROW(distance_ratio({1}, {1, 2}), std::invalid_argument);

  // compare_sets pairs each controller's distance from its start, valid on both engines only
  std::vector<EvaluationResult> a, b;
  for (int i = 0; i < 3; ++i) {
    a.push_back(ending_at(0.3 * (i + 1), 0.4 * (i + 1), 0, 0.5, i));  // 0.5, 1.0, 1.5 m
    b.push_back(ending_at(0, i + 1.0, 0, 0.5, i));                    // 1, 2, 3 m
  }
  a.push_back(ending_at(5, 0, 0, 0.5, 3));
  b.push_back(ending_at(0, 0, 0, 0.5, 3));
  b[3].status = Status::kNumericalFailure;  // left out of the pairs
  const auto s = compare_sets(a, b);
  EXPECT_EQ(s.distance.controllers, 3);
  EXPECT_NEAR(s.distance.ratio, 0.5, 1e-12);
  EXPECT_NEAR(s.distance.hi - s.distance.lo, 0, 1e-12);
}

// the forward grid is the Duty-Factor grid the QD variants and the analysis use: a leg's duty
// factor goes to its nearest level of 0, 0.25, ..., 1, not to a fifth of [0, 1]
TEST(EngineComparisonTest, ForwardCellsAreTheDutyFactorGridsNearestLevels) {
  const EvaluationResult below = ending_at(0, 0, 0, 0.37), above = ending_at(0, 0, 0, 0.38);
  EXPECT_EQ(descriptor_cells(below)[1], grid_cell(below.duty_factor));
  // 0.37 is nearest 0.25, 0.38 nearest 0.5 (both in the same fifth, [0.2, 0.4))
  EXPECT_NE(descriptor_cells(below)[1], descriptor_cells(above)[1]);
  // 0.9 and 1.0 are both nearest 1
  EXPECT_EQ(descriptor_cells(ending_at(0, 0, 0, 0.9))[1],
            descriptor_cells(ending_at(0, 0, 0, 1.0))[1]);
  // navigation: the container score's grid, -1 outside it
  EXPECT_EQ(descriptor_cells(below)[0], navigation_grid_cell(0, 0));
  EXPECT_EQ(descriptor_cells(ending_at(2.3, 0, 0, 0.5))[0], -1);
}

}  // namespace
}  // namespace ruda
