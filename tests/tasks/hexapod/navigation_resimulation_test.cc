#include "tasks/hexapod/navigation_resimulation.h"

#include <gtest/gtest.h>

#include "engine/batch_evaluator.h"
#include "engine/random_genomes.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

TEST(NavigationResimulationTest, ResimulatesEveryActionAndMeasuresTheDisagreement) {
  // a repertoire of 40 random controllers, evaluated from rest
  const mjModel* m = testing::hexapod_model();
  BatchEvaluator ev(m, 2);
  std::vector<Genome> genomes = random_genomes(17, 40);
  EuclideanMetric euclid;
  Archive archive({0.1, 15}, &euclid, 0.0);
  for (const auto& r : ev.evaluate(genomes)) {
    Individual ind = individual_from_result(r, {}, {});
    ind.genome = genomes[r.index];
    Eigen::VectorXd d(1);
    d << static_cast<double>(r.index);
    archive.add(std::move(ind), d);
  }
  NavigationConfig c;
  c.goals = 2;
  c.max_actions = 6;
  NavigationTask nav(c);
  ResimulationReport rep = resimulate_navigation(nav, archive, m);
  EXPECT_GT(rep.actions, 0);
  EXPECT_LE(rep.actions, 12);
  EXPECT_GE(rep.task_score, -6.0);
  EXPECT_LE(rep.task_score, 0.0);
  // an action taken from a moving, tilted robot does not replay its stored displacement exactly
  EXPECT_GT(rep.prediction_error_mean, 0.0);
  EXPECT_GE(rep.prediction_error_max, rep.prediction_error_mean);
}

TEST(NavigationResimulationTest, ContinuingEpisodesStartWhereTheLastOneEnded) {
  const mjModel* m = testing::hexapod_model();
  EpisodePlan plan = make_episode_plan(m);
  DataPtr d = make_data(m);
  Genome g = random_genome(3, 1);
  EvaluationResult first = run_episode(m, plan, d.get(), g, 0);
  EvaluationResult second = run_episode(m, plan, d.get(), g, 1, EpisodeStart::kContinue);
  ASSERT_TRUE(first.valid() && second.valid());
  // the second episode starts at the first one's end: its first stream sample is near there
  EXPECT_NEAR(second.streams[12 * kSamples], first.final_pose.x, 0.5);
  EXPECT_NE(second.final_pose.x, first.final_pose.x);
}

}  // namespace
}  // namespace ruda
