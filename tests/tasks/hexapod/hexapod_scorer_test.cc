#include "tasks/hexapod/hexapod_scorer.h"

#include <gtest/gtest.h>

#include <cstring>

#include "engine/batch_evaluator.h"
#include "engine/controller.h"
#include "engine/random_genomes.h"
#include "qd/nn/conv_autoencoder.h"
#include "qd/qd_loop.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

using testing::hexapod_model;

TEST(HexapodScorerTest, IndividualsCarryStreamsFeaturesFitnessAndDescriptor) {
  BatchEvaluator ev(hexapod_model(), 2);
  HexapodScorer scorer(
      ev, [](const EvaluationResult& r) { return r.final_pose.x; },
      [](const EvaluationResult& r) {
        Eigen::VectorXd d(2);
        d << r.final_pose.x, r.final_pose.y;
        return d;
      });
  std::vector<Genome> genomes = random_genomes(4, 3);
  std::vector<EvaluationResult> direct = ev.evaluate(genomes);
  scorer.submit(genomes);
  Scored s;
  int seen = 0;
  while (scorer.next(s)) {
    ++seen;
    ASSERT_TRUE(s.valid);
    const EvaluationResult& r = direct[s.index];
    const Individual& ind = s.individual;
    ASSERT_EQ(ind.observation.size(), static_cast<size_t>(kStreams * kSamples));
    EXPECT_EQ(ind.observation[12 * kSamples + 29], r.final_pose.x);
    ASSERT_EQ(ind.features.size(), static_cast<size_t>(kFeatureCount));
    EXPECT_EQ(ind.features[kFeatureFinalPose + 5], r.final_pose.yaw);
    EXPECT_EQ(ind.features[kFeatureFinalPoseInitial + 1], r.final_pose_initial.y);
    EXPECT_EQ(ind.features[kFeatureDutyFactor + 2], r.duty_factor[2]);
    EXPECT_EQ(ind.features[kFeatureBodyOrientation + 4], r.body_orientation[4]);
    EXPECT_EQ(ind.fitness, r.final_pose.x);
    EXPECT_EQ(ind.hand_descriptor[1], r.final_pose.y);
  }
  EXPECT_EQ(seen, 3);
}

// a few AURORA iterations on the hexapod with the paper's auto-encoder
RowMatrix run_aurora(int threads, int iterations, IterationStats* last) {
  BatchEvaluator ev(hexapod_model(), threads);
  HexapodScorer scorer(ev, [](const EvaluationResult& r) { return r.final_pose.x; }, {});
  EuclideanMetric euclid;
  AutoEncoderConfig ae;
  ae.max_epochs = 3;
  ae.threads = threads;
  Rng init(1);
  LearnedDescriptors source(std::make_unique<ConvAutoEncoder>(ae, init));
  LoopConfig c;
  c.genome_size = kGenomeSize;
  c.batch_size = 32;
  c.size_control.target = 100;
  c.seed = 11;
  QdLoop loop(c, scorer, source, euclid);
  for (int i = 0; i < iterations; ++i) *last = loop.step();
  return loop.archive().descriptors();
}

TEST(HexapodAuroraTest, AFewIterationsFillTheArchiveIdenticallyWhateverTheThreadCount) {
  IterationStats one, two;
  RowMatrix a = run_aurora(1, 4, &one), b = run_aurora(2, 4, &two);
  EXPECT_GT(a.rows(), 10);
  EXPECT_EQ(a.cols(), 10);
  EXPECT_EQ(one.evaluated, 32);
  EXPECT_GT(one.evals_per_s, 0);
  ASSERT_EQ(a.rows(), b.rows());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
}

}  // namespace
}  // namespace ruda
