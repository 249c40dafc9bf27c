#include "engine/replay.h"

#include <gtest/gtest.h>

#include <cstring>

#include "engine/random_genomes.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

using testing::hexapod_model;
using testing::results_identical;

class ReplayTest : public ::testing::Test {
 protected:
  const mjModel* m = hexapod_model();
  EpisodePlan plan = make_episode_plan(m);
  DataPtr d = make_data(m);
};

TEST_F(ReplayTest, ReproducesTheEvaluationAndRecordsEveryState) {
  const Genome g = random_genome(7, 3);
  const EvaluationResult evaluated = run_episode(m, plan, d.get(), g, 0);
  DataPtr other = make_data(m);
  const Replay r = replay_genome(m, plan, other.get(), g, kEpisodeSeconds);
  EXPECT_TRUE(results_identical(r.result, evaluated));
  ASSERT_EQ(r.states(), plan.total_steps + 1);
  // the last state is the one the final pose was read from
  EXPECT_EQ(r.state(r.states() - 1)[0], evaluated.final_pose.x);
  EXPECT_EQ(r.state(r.states() - 1)[1], evaluated.final_pose.y);
  // the first is the model's initial state
  EXPECT_EQ(0, std::memcmp(r.state(0), m->qpos0, sizeof(double) * m->nq));
}

TEST_F(ReplayTest, LongerReplaysContinueWhereTheEpisodeEnded) {
  const Genome g = random_genome(7, 3);
  const Replay three = replay_genome(m, plan, d.get(), g, kEpisodeSeconds);
  const Replay longer = replay_genome(m, plan, d.get(), g, 5.0);
  EXPECT_TRUE(results_identical(three.result, longer.result));
  EXPECT_GE(longer.seconds(), 5.0 - 1e-9);
  ASSERT_GT(longer.states(), three.states());
  EXPECT_EQ(0,
            std::memcmp(longer.qpos.data(), three.qpos.data(), sizeof(double) * three.qpos.size()));
  // the robot keeps moving after the first episode
  const double* a = longer.state(three.states() - 1);
  const double* b = longer.state(longer.states() - 1);
  EXPECT_NE(0, std::memcmp(a, b, sizeof(double) * m->nq));
}

TEST_F(ReplayTest, FindsTheStateNearestToATime) {
  const Replay r = replay_genome(m, plan, d.get(), random_genome(1, 1), 1.0);
  EXPECT_EQ(r.state_at(0), 0);
  EXPECT_EQ(r.state_at(1.0 / 30), 7);  // 6.67 steps of 5 ms
  EXPECT_EQ(r.state_at(100.0), r.states() - 1);
}

TEST_F(ReplayTest, AnInvalidGenomeGivesItsStatusAndNoContinuation) {
  Genome bad = random_genome(1, 1);
  bad[5] = std::nan("");
  const Replay r = replay_genome(m, plan, d.get(), bad, 6.0);
  EXPECT_EQ(r.result.status, Status::kBadGenome);
  EXPECT_EQ(r.states(), 0);
}

}  // namespace
}  // namespace ruda
