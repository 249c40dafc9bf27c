#include "tasks/hexapod/hexapod_qd_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/episode.h"
#include "tasks/hexapod/hexapod_scorer.h"

namespace ruda {
namespace {

constexpr TaskKind kTasks[] = {TaskKind::kNavigation, TaskKind::kForward, TaskKind::kHalfRoll};

// an evaluation with a given final pose (world and start frame), duty factors and body
// orientation
EvaluationResult result(double x, double y, double yaw, double pitch, double duty) {
  EvaluationResult r;
  r.final_pose = {x, y, 0.1, 0.2, pitch, yaw};
  r.final_pose_initial = {x, y, 0.0, 0.2, pitch, yaw};
  r.duty_factor.fill(duty);
  r.body_orientation.fill(1 - duty);
  return r;
}

TEST(HexapodQdMetricsTest, TheFitnessIsTheQdTasksOwnFromTheRecordedFeatures) {
  // an elite of a variant without fitness (RUDA) gets what AURORA's archive would have stored
  const EvaluationResult results[] = {result(1.2, -0.4, 0.7, -1.1, 0.5),
                                      result(-3, 2, -2.9, 1.4, 0.25), result(0, 0, 0, 0, 1)};
  for (TaskKind task : kTasks) {
    SCOPED_TRACE(task_name(task));
    const QdTask t = make_qd_task(task);
    for (const auto& r : results) {
      const Individual with = individual_from_result(r, t.fitness, {});
      const Individual without = individual_from_result(r, {}, {});
      EXPECT_TRUE(std::isnan(without.fitness));
      EXPECT_EQ(qd_fitness(task, without), with.fitness);  // bit for bit
    }
  }
}

TEST(HexapodQdMetricsTest, TheOffsetIsTheFitnesssLowerBound) {
  // the worst poses a valid episode can end in: every fitness less the offset is >= 0
  EXPECT_EQ(qd_score_offset(TaskKind::kNavigation), -std::numbers::pi);
  EXPECT_EQ(qd_score_offset(TaskKind::kHalfRoll), -1.5 * std::numbers::pi);
  EXPECT_EQ(qd_score_offset(TaskKind::kForward), -kMaxHorizontalTravel);
  const EvaluationResult worst[] = {
      result(-kMaxHorizontalTravel, 0, 0, std::numbers::pi / 2, 0),  // backwards, upright up
      result(1, 1e-9, -std::numbers::pi, -std::numbers::pi / 2, 0),
      result(0.3, 2, std::numbers::pi, std::numbers::pi / 2, 0),
      result(0.3, 2, std::numbers::pi, std::numbers::pi, 0)};  // nose straight down
  for (TaskKind task : kTasks) {
    for (const auto& r : worst) {
      const Individual e = individual_from_result(r, {}, {});
      EXPECT_GE(qd_fitness(task, e) - qd_score_offset(task), 0) << task_name(task);
    }
  }
  // the halfroll's worst is reached: the paper's pitch pi (nose down) is 3 pi / 2 from -pi/2
  EXPECT_DOUBLE_EQ(qd_fitness(TaskKind::kHalfRoll, individual_from_result(worst[3], {}, {})),
                   -1.5 * std::numbers::pi);
}

TEST(HexapodQdMetricsTest, AnArchiveGoesIntoBothGridsByItsFeatures) {
  // two elites in one Duty-Factor cell (duty 0.5, 0.52), a third apart; their body orientation
  // (1 - duty) likewise
  const std::vector<Individual> elites = {individual_from_result(result(1, 0, 0, 0, 0.5), {}, {}),
                                          individual_from_result(result(2, 0, 0, 0, 0.52), {}, {}),
                                          individual_from_result(result(4, 0, 0, 0, 0), {}, {})};
  const ArchiveQdMetrics m = archive_qd_metrics(TaskKind::kForward, elites);
  for (HandCodedSpace space : {HandCodedSpace::kDutyFactor, HandCodedSpace::kBodyOrientation}) {
    SCOPED_TRACE(space_name(space));
    const QdMetrics& g = m.on(space);
    EXPECT_EQ(g.elites, 3u);
    EXPECT_EQ(g.cells, kGridCells);
    EXPECT_EQ(g.filled_cells, 2);
    EXPECT_DOUBLE_EQ(g.coverage, 100.0 * 2 / kGridCells);
    EXPECT_DOUBLE_EQ(g.qd_score, (2 + 10) + (4 + 10));  // the cells' best x, offset -10 m
    EXPECT_EQ(g.max_fitness, 4);
    EXPECT_DOUBLE_EQ(g.mean_fitness, 7.0 / 3);
  }
  const auto v = qd_metric_values(m);
  EXPECT_EQ(v[0], m.duty_factor.qd_score);
  EXPECT_EQ(v[1], m.duty_factor.coverage);
  EXPECT_EQ(v[2], m.body_orientation.qd_score);
  EXPECT_EQ(v[3], m.body_orientation.coverage);
  EXPECT_EQ(v[4], 4);
  EXPECT_DOUBLE_EQ(v[5], 7.0 / 3);
  // an empty archive: nothing covered, no fitness
  const ArchiveQdMetrics none = archive_qd_metrics(TaskKind::kHalfRoll, {});
  EXPECT_EQ(none.duty_factor.qd_score, 0);
  EXPECT_TRUE(std::isnan(qd_metric_values(none)[4]));
}

}  // namespace
}  // namespace ruda
