#include "qd/qd_loop.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "qd/descriptor_normalisation.h"
#include "qd/nn/conv_autoencoder.h"
#include "qd/pca_encoder.h"
#include "tests/qd/synthetic_scorer.h"

namespace ruda {
namespace {

using testing::SyntheticScorer;

LoopConfig synthetic_config() {
  LoopConfig c;
  c.batch_size = 32;
  c.genome_size = testing::kSyntheticGenes;
  c.size_control.target = 150;
  c.size_control.alpha = 1e-4;
  c.seed = 7;
  return c;
}

TEST(QdLoopTest, AuroraFillsTheContainerOnASyntheticTask) {
  SyntheticScorer scorer;
  EuclideanMetric euclid;
  LearnedDescriptors source(std::make_unique<PcaEncoder>(20, PcaConfig{2, true}));
  QdLoop loop(synthetic_config(), scorer, source, euclid);
  IterationStats first = loop.step();
  EXPECT_EQ(first.evaluated, 64);
  EXPECT_TRUE(first.encoder_updated);
  EXPECT_GT(first.added, 0);
  std::vector<std::size_t> sizes;
  int updates = 1;
  for (int i = 1; i < 200; ++i) {
    IterationStats s = loop.step();
    updates += s.encoder_updated;
    EXPECT_EQ(s.added + s.replaced + s.rejected, 32);
    if (i >= 150) sizes.push_back(s.archive_size);
  }
  EXPECT_EQ(updates, 6);  // 0, 10, 30, 60, 100, 150
  for (std::size_t n : sizes) {
    EXPECT_GT(n, 0.6 * 150);
    EXPECT_LT(n, 1.4 * 150);
  }
  EXPECT_EQ(loop.evaluations(), 64 + 199 * 32);
  // fitness statistics are over the archive
  IterationStats s = loop.step();
  EXPECT_LE(s.fitness_max, 0.0);
  EXPECT_LE(s.fitness_mean, s.fitness_max);
}

TEST(QdLoopTest, HandCodedAndMeanStreamSourcesRunWithoutUpdates) {
  for (int kind = 0; kind < 2; ++kind) {
    SyntheticScorer scorer;
    EuclideanMetric euclid;
    HandCodedDescriptors hand(2);
    MeanStreamDescriptors means(2, 10);
    DescriptorSource& source = kind ? static_cast<DescriptorSource&>(means) : hand;
    QdLoop loop(synthetic_config(), scorer, source, euclid);
    for (int i = 0; i < 30; ++i) EXPECT_FALSE(loop.step().encoder_updated);
    EXPECT_GT(loop.archive().size(), 20u);
    EXPECT_EQ(loop.archive().dimension(), 2);
  }
}

TEST(QdLoopTest, ARefillReAddsAtOneMinusEpsilonOfTheThresholdAsTheLabsCode) {
  SyntheticScorer scorer;
  EuclideanMetric euclid;
  HandCodedDescriptors hand(2);
  QdLoop loop(synthetic_config(), scorer, hand, euclid);
  for (int i = 0; i < 5; ++i) loop.step();
  const auto d = loop.archive().descriptors();
  const std::size_t n = loop.archive().size();
  ASSERT_GT(n, 10u);
  double nearest = std::numeric_limits<double>::infinity();
  for (Eigen::Index i = 0; i < d.rows(); ++i) {
    for (Eigen::Index j = i + 1; j < d.rows(); ++j) {
      nearest = std::min(nearest, (d.row(i) - d.row(j)).norm());
    }
  }
  // l just above the closest pair's distance: re-added at l, one of the pair would go; at
  // l (1 - epsilon) every elite stays, and l is l again afterwards
  const double eps = loop.config().archive.epsilon, l = nearest / (1 - eps / 2);
  loop.archive().set_threshold(l);
  EXPECT_EQ(loop.redescribe_and_refill(), 0u);
  EXPECT_EQ(loop.archive().size(), n);
  EXPECT_EQ(loop.archive().threshold(), l);
  // past the rule: l (1 - epsilon) above the closest pair's distance loses one of the pair
  loop.archive().set_threshold(nearest / (1 - 2 * eps));
  EXPECT_GE(loop.redescribe_and_refill(), 1u);
}

TEST(QdLoopTest, OneSeedGivesTheSameArchiveWhateverTheThreadCount) {
  for (bool normalise : {false, true}) {
    std::vector<RowMatrix> archives;
    for (int threads : {1, 2}) {
      SyntheticScorer scorer;
      scorer.use_fitness = false;
      EuclideanMetric euclid;
      AutoEncoderConfig ae;
      ae.shape = {2, 10, 6, 3, 8, 2};
      ae.max_epochs = 5;
      ae.threads = threads;
      Rng init(3);
      auto learned =
          std::make_unique<LearnedDescriptors>(std::make_unique<ConvAutoEncoder>(ae, init));
      std::unique_ptr<DescriptorSource> source = std::move(learned);
      if (normalise) source = std::make_unique<NormalisedDescriptors>(std::move(source));
      QdLoop loop(synthetic_config(), scorer, *source, euclid);
      for (int i = 0; i < 35; ++i) loop.step();
      archives.push_back(loop.archive().descriptors());
    }
    ASSERT_EQ(archives[0].rows(), archives[1].rows()) << "normalise " << normalise;
    EXPECT_EQ(
        std::memcmp(archives[0].data(), archives[1].data(), archives[0].size() * sizeof(double)), 0)
        << "normalise " << normalise;
  }
}

}  // namespace
}  // namespace ruda

namespace ruda {
namespace {

using testing::LowestFirstCoordinate;

TEST(QdLoopTest, RelevanceFillsTheBufferAndRedescribesItAfterEncoderUpdates) {
  SyntheticScorer scorer;
  scorer.use_fitness = false;
  LearnedDescriptors source(std::make_unique<PcaEncoder>(20, PcaConfig{2, true}));
  RelevanceBuffer buffer(5);
  RelevanceMetric metric(buffer, 3);
  LowestFirstCoordinate solver;
  QdLoop loop(synthetic_config(), scorer, source, metric);
  loop.use_relevance(solver, buffer, 10);
  for (int i = 0; i <= 30; ++i) {
    IterationStats s = loop.step();
    EXPECT_EQ(s.relevant, i > 0 && i % 10 == 0 ? 3 : -1) << "iteration " << i;
  }
  // 3 pushes of 3 into a buffer of 5; iteration 30 updated the encoder before the solver ran,
  // and iteration 10's members were redescribed then
  EXPECT_EQ(buffer.size(), 5u);
  std::vector<const Individual*> members;
  for (const auto& m : buffer.members()) members.push_back(&m);
  RowMatrix fresh = source.describe(members);
  EXPECT_LT((fresh - buffer.descriptors()).norm(), 1e-9);
  EXPECT_GT(loop.archive().size(), 10u);
}

// the same single elite, every time: it soon sits on k copies of itself in the buffer
class AlwaysTheSameElite : public TaskSolver {
 public:
  std::vector<std::size_t> solve(const Archive& a, Rng&) const override {
    std::size_t best = 0;
    for (std::size_t i = 1; i < a.size(); ++i) {
      if (a.elite(i).id < a.elite(best).id) best = i;
    }
    return {best};
  }
};

TEST(QdLoopTest, AnEliteOnKCopiesOfItselfDoesNotBlowUpTheThreshold) {
  // its relevance is 1e12 (distance 0 to its k nearest members): a mean over the elites made
  // the threshold jump by ~1e11 and the archive collapse to one elite
  SyntheticScorer scorer;
  scorer.use_fitness = false;
  HandCodedDescriptors source(2);
  RelevanceBuffer buffer(50);
  RelevanceMetric metric(buffer, 3);
  AlwaysTheSameElite solver;
  QdLoop loop(synthetic_config(), scorer, source, metric);
  loop.use_relevance(solver, buffer, 2);
  double last = 0;
  for (int i = 0; i <= 40; ++i) {
    IterationStats s = loop.step();
    if (i > 0) {
      EXPECT_LT(s.threshold, 10 * last) << "iteration " << i;
    }
    last = s.threshold;
  }
  EXPECT_GT(loop.archive().size(), 20u);
}

// the genome's size is the task's to say: a loop left without it refuses to start
TEST(QdLoopTest, AGenomeSizeMustBeGiven) {
  SyntheticScorer scorer;
  HandCodedDescriptors source(2);
  EuclideanMetric euclid;
  LoopConfig c = synthetic_config();
  c.genome_size = 0;
  EXPECT_THROW(QdLoop(c, scorer, source, euclid), std::invalid_argument);
}

}  // namespace
}  // namespace ruda

namespace ruda {
namespace {

TEST(ScheduleCountsTest, ThePapersScheduleAndAReducedOne) {
  // 15 000 iterations: encoder updates at 0, 10, 30, ..., 14 850 (55); the task solver at 10,
  // 20, ..., 14 990; a refill ending every 10th iteration
  const ScheduleCounts paper = schedule_counts(LoopConfig{}, 10, 15000);
  EXPECT_EQ(paper.encoder_updates, 55);
  EXPECT_EQ(paper.solver_calls, 1499);
  EXPECT_EQ(paper.refills, 1500);
  const ScheduleCounts small = schedule_counts(LoopConfig{}, 10, 1280);
  EXPECT_EQ(small.encoder_updates, 16);  // ..., 1050, 1200
  EXPECT_EQ(small.solver_calls, 127);
  EXPECT_EQ(small.refills, 128);
  EXPECT_TRUE(task_solver_due(10, 10));
  EXPECT_FALSE(task_solver_due(0, 10));
}

}  // namespace
}  // namespace ruda
