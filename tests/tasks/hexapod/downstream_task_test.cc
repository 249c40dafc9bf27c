#include "tasks/hexapod/downstream_task.h"

#include <gtest/gtest.h>

#include <numbers>

#include "tasks/hexapod/qd_tasks.h"

namespace ruda {
namespace {

constexpr double kPi = std::numbers::pi;

// an elite whose final pose is (x, y, pitch) and whose displacement is (dx, dy, dyaw)
Individual elite(double x, double y, double pitch = 0, double dx = 0, double dy = 0,
                 double dyaw = 0) {
  Individual i;
  i.features.assign(kFeatureCount, 0.0);
  i.features[kFeatureFinalPose + 0] = x;
  i.features[kFeatureFinalPose + 1] = y;
  i.features[kFeatureFinalPose + 4] = pitch;
  i.features[kFeatureFinalPoseInitial + 0] = dx;
  i.features[kFeatureFinalPoseInitial + 1] = dy;
  i.features[kFeatureFinalPoseInitial + 5] = dyaw;
  return i;
}

class DownstreamTaskTest : public ::testing::Test {
 protected:
  EuclideanMetric euclid;
  Archive archive{{0.1, 15}, &euclid, 0.0};  // threshold 0: every distinct elite is kept
  Rng rng{1};
  void add(Individual i) {
    Eigen::VectorXd d(1);
    d << static_cast<double>(archive.size());
    archive.add(std::move(i), d);
  }
};

TEST_F(DownstreamTaskTest, ForwardUsesTheTenFurthestAndScoresMaxAndMean) {
  for (int i = 0; i < 20; ++i) add(elite(0.1 * i, 0));
  auto task = make_downstream_task(TaskKind::kForward);
  std::vector<std::size_t> used = task->solve(archive, rng);
  ASSERT_EQ(used.size(), 10u);
  EXPECT_EQ(used.front(), 19u);
  for (std::size_t s : used) EXPECT_GE(s, 10u);
  EXPECT_DOUBLE_EQ(task->task_score(archive), 1.9);
  EXPECT_NEAR(task->container_score(archive), 0.95, 1e-12);
}

TEST_F(DownstreamTaskTest, HalfRollUsesThoseClosestToOnTheirBack) {
  for (int i = 0; i < 12; ++i) add(elite(0, 0, -kPi / 2 + 0.1 * i));
  add(elite(0, 0, -kPi / 2 - 0.05));
  auto task = make_downstream_task(TaskKind::kHalfRoll);
  std::vector<std::size_t> used = task->solve(archive, rng);
  ASSERT_EQ(used.size(), 10u);
  EXPECT_EQ(used[0], 0u);   // exactly on its back
  EXPECT_EQ(used[1], 12u);  // 0.05 away
  EXPECT_NEAR(task->task_score(archive), 0.0, 1e-12);
  double mean = 0;
  for (int i = 0; i < 12; ++i) mean += 0.1 * i;
  EXPECT_NEAR(task->container_score(archive), -(mean + 0.05) / 13, 1e-12);
}

TEST_F(DownstreamTaskTest, NavigationReachesAGoalWithAHandBuiltRepertoire) {
  // steps of 0.5 m and of 0.05 m along x and y, and a quarter turn on the spot
  for (double s : {0.5, 0.05}) {
    add(elite(0, 0, 0, s, 0));
    add(elite(0, 0, 0, -s, 0));
    add(elite(0, 0, 0, 0, s));
    add(elite(0, 0, 0, 0, -s));
  }
  NavigationTask nav;
  NavigationOutcome o = nav.navigate(archive, {}, 1.0, 0.57);
  EXPECT_TRUE(o.reached);
  EXPECT_EQ(o.actions.size(), 4u);  // 0.5 x, 0.5 y, 0.5 x, 0.05 y: within 0.02 m
  EXPECT_LE(o.final_distance, 0.05);
  EXPECT_EQ(nav.solve(archive, rng).size() > 0, true);
}

TEST_F(DownstreamTaskTest, NavigationFailsCleanlyWhenNoElitePointsTheWay) {
  add(elite(0, 0, 0, 0.5, 0));  // only forward
  NavigationTask nav;
  NavigationOutcome o = nav.navigate(archive, {}, -3.0, 0.0);
  EXPECT_FALSE(o.reached);
  EXPECT_TRUE(o.actions.empty());
  EXPECT_DOUBLE_EQ(o.final_distance, 3.0);
  // only the first fixed goal (7 m straight ahead: 14 steps) is reachable; the 49 others each
  // cost max_actions
  EXPECT_DOUBLE_EQ(nav.task_score(archive), -(14.0 + 49 * nav.config().max_actions) / 50);
}

TEST_F(DownstreamTaskTest, ComposingADisplacementRotatesItIntoTheRobotsFrame) {
  Displacement p = compose({1, 1, kPi / 2}, {0.5, 0, 0.1});
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 1.5, 1e-12);
  EXPECT_NEAR(p.yaw, kPi / 2 + 0.1, 1e-12);
}

TEST_F(DownstreamTaskTest, NavigationCoverageCountsGridCells) {
  add(elite(0.01, 0.01));
  add(elite(0.02, 0.02));  // same cell (cells are 0.088 m wide)
  add(elite(1.0, -1.0));
  add(elite(3.0, 0.0));   // outside [-2.2, 2.2]
  add(elite(-2.2, 2.2));  // on the edge: inside
  NavigationTask nav;
  EXPECT_DOUBLE_EQ(nav.container_score(archive), 3.0);
}

TEST_F(DownstreamTaskTest, FixedGoalsAreSevenMetresApart) {
  NavigationTask nav;
  auto goals = nav.fixed_goals();
  ASSERT_EQ(goals.size(), 50u);
  EXPECT_NEAR(std::hypot(goals[0].first, goals[0].second), 7.0, 1e-12);
  for (std::size_t k = 1; k < goals.size(); ++k) {
    EXPECT_NEAR(
        std::hypot(goals[k].first - goals[k - 1].first, goals[k].second - goals[k - 1].second), 7.0,
        1e-9);
  }
}

TEST(QdTaskTest, FitnessAndDescriptorsFollowTheTables) {
  // a circular arc from the origin to (1, 1) arrives heading +y: no orientation error
  EXPECT_NEAR(circular_orientation_fitness(1, 1, kPi / 2), 0.0, 1e-12);
  EXPECT_NEAR(circular_orientation_fitness(1, 0, 0), 0.0, 1e-12);
  EXPECT_NEAR(circular_orientation_fitness(1, 0, 0.3), -0.3, 1e-12);
  EvaluationResult r;
  r.final_pose = {0.4, -0.2, 0.1, 0.3, -1.0, 0.7};
  r.final_pose_initial = {1, 1, 0, 0, 0, kPi / 2};
  r.duty_factor = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
  QdTask nav = make_qd_task(TaskKind::kNavigation);
  EXPECT_NEAR(nav.fitness(r), 0.0, 1e-12);
  EXPECT_EQ(nav.descriptor(r)[1], 1.0);
  EXPECT_EQ(nav.default_target, 1500u);
  QdTask fwd = make_qd_task(TaskKind::kForward);
  EXPECT_EQ(fwd.fitness(r), 0.4);
  EXPECT_EQ(fwd.descriptor(r).size(), 6);
  EXPECT_EQ(fwd.descriptor(r)[5], 0.6);
  QdTask roll = make_qd_task(TaskKind::kHalfRoll);
  EXPECT_NEAR(roll.fitness(r), -std::abs(-1.0 + kPi / 2), 1e-12);
  EXPECT_EQ(roll.descriptor(r)[0], 0.7);
  EXPECT_EQ(roll.descriptor(r)[1], 0.3);
  EXPECT_THROW(parse_task("swim"), std::invalid_argument);
}

}  // namespace
}  // namespace ruda
