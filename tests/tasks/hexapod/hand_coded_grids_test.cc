#include "tasks/hexapod/hand_coded_grids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tasks/hexapod/hexapod_scorer.h"

namespace ruda {
namespace {

Individual with_duty(const std::array<double, 6>& duty) {
  Individual e;
  e.features.assign(kFeatureCount, 0.0);
  for (int k = 0; k < 6; ++k) e.features[kFeatureDutyFactor + k] = duty[k];
  return e;
}

TEST(HandCodedGridsTest, ValuesGoToTheNearestOfFiveLevels) {
  EXPECT_EQ(grid_cell({0, 0, 0, 0, 0, 0}), 0);
  EXPECT_EQ(grid_cell({1, 1, 1, 1, 1, 1}), kGridCells - 1);
  EXPECT_EQ(grid_cell({0, 0, 0, 0, 0, 0.3}), 1);         // 0.3 is nearest 0.25
  EXPECT_EQ(grid_cell({0.6, 0, 0, 0, 0, 0}), 2 * 3125);  // nearest 0.5, first dimension
  EXPECT_EQ(grid_cell({0.12, 0, 0, 0, 0, 0}), 0);
}

TEST(HandCodedGridsTest, NestedLayoutPlacesEveryCellOnce) {
  std::set<std::pair<int, int>> seen;
  for (long c = 0; c < kGridCells; ++c) {
    const auto p = nested_position(c);
    ASSERT_GE(p[0], 0);
    ASSERT_LT(p[0], 125);
    ASSERT_GE(p[1], 0);
    ASSERT_LT(p[1], 125);
    seen.insert({p[0], p[1]});
  }
  EXPECT_EQ(seen.size(), static_cast<std::size_t>(kGridCells));
  // dimensions 1 and 2 choose the outer block, 5 and 6 the inner cell
  EXPECT_EQ(nested_position(grid_cell({1, 0, 0, 0, 0, 0})), (std::array<int, 2>{100, 0}));
  EXPECT_EQ(nested_position(grid_cell({0, 0, 0, 0, 0, 1})), (std::array<int, 2>{0, 4}));
  EXPECT_EQ(nested_position(grid_cell({0, 0, 0.25, 0.5, 0, 0})), (std::array<int, 2>{5, 10}));
}

TEST(HandCodedGridsTest, CoverageCountsCellsWhoseBestEliteReachesTheMinimum) {
  // three elites in one cell (best 0.9) and one in another (0.2)
  const std::vector<Individual> elites = {
      with_duty({1, 1, 1, 1, 1, 1}), with_duty({1, 1, 1, 1, 1, 0.9}),
      with_duty({0.95, 1, 1, 1, 1, 1}), with_duty({0, 0, 0, 0, 0, 0})};
  const auto best = best_score_per_cell(HandCodedSpace::kDutyFactor, elites, {0.5, 0.9, 0.1, 0.2});
  EXPECT_DOUBLE_EQ(best[kGridCells - 1], 0.9);
  EXPECT_DOUBLE_EQ(best[0], 0.2);
  EXPECT_TRUE(std::isnan(best[1]));
  const auto curve = coverage_curve(best, {-1, 0.2, 0.5, 0.95});
  EXPECT_DOUBLE_EQ(curve[0], 2.0 / kGridCells);
  EXPECT_DOUBLE_EQ(curve[1], 2.0 / kGridCells);  // >= f counts
  EXPECT_DOUBLE_EQ(curve[2], 1.0 / kGridCells);
  EXPECT_DOUBLE_EQ(curve[3], 0.0);
  EXPECT_THROW(best_score_per_cell(HandCodedSpace::kDutyFactor, elites, {1.0}),
               std::invalid_argument);
}

TEST(HandCodedGridsTest, TheBodyOrientationSpaceReadsItsOwnFeatures) {
  Individual e;
  e.features.assign(kFeatureCount, 0.0);
  e.features[kFeatureBodyOrientation + 5] = 1;  // yaw below, the last dimension
  EXPECT_EQ(grid_cell(space_coordinates(HandCodedSpace::kBodyOrientation, e)), 4);
  EXPECT_EQ(grid_cell(space_coordinates(HandCodedSpace::kDutyFactor, e)), 0);
}

}  // namespace
}  // namespace ruda
