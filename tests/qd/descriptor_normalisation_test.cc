#include "qd/descriptor_normalisation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "qd/pca_encoder.h"
#include "qd/qd_loop.h"
#include "tests/qd/synthetic_scorer.h"

namespace ruda {
namespace {

// one stream of one sample per dimension: the mean-stream descriptor is the observation itself
Individual with_means(std::vector<double> means) {
  Individual ind;
  ind.observation = std::move(means);
  return ind;
}

std::unique_ptr<DescriptorSource> identity_means(int dimension) {
  return std::make_unique<MeanStreamDescriptors>(dimension, 1);
}

TEST(DescriptorNormalisationTest, ZScoresWithTheContainersMeanAndPopulationStd) {
  // container: dimension 0 takes 1, 2, 6 (mean 3, population std sqrt(14/3)); dimension 1
  // takes 10, 10, 10 (no spread: only centred)
  std::vector<Individual> container = {with_means({1, 10}), with_means({2, 10}),
                                       with_means({6, 10})};
  NormalisedDescriptors source(identity_means(2));
  Individual offspring = with_means({4, 7});
  EXPECT_EQ(source.describe({&offspring}), (RowMatrix(1, 2) << 4, 7).finished())
      << "raw before any fit";
  EXPECT_TRUE(source.fit_to_container(pointers_to(container)));
  const RowMatrix d = source.describe({&offspring});
  EXPECT_NEAR(d(0, 0), (4 - 3) / std::sqrt(14.0 / 3.0), 1e-12);
  EXPECT_DOUBLE_EQ(d(0, 1), -3.0);
  // the container against itself: mean 0, population std 1 where there is spread
  const RowMatrix c = source.describe(pointers_to(container));
  EXPECT_NEAR(c.col(0).mean(), 0.0, 1e-12);
  EXPECT_NEAR(std::sqrt(c.col(0).squaredNorm() / 3), 1.0, 1e-12);
  EXPECT_TRUE(c.col(1).isZero());
  // an empty container leaves descriptors raw again
  source.fit_to_container({});
  EXPECT_EQ(source.describe({&offspring}), (RowMatrix(1, 2) << 4, 7).finished());
}

TEST(DescriptorNormalisationTest, AnEncoderUpdateDropsTheOldStatistics) {
  NormalisedDescriptors source(
      std::make_unique<LearnedDescriptors>(std::make_unique<PcaEncoder>(3, PcaConfig{1, false})));
  EXPECT_TRUE(source.learns());
  std::vector<Individual> inds = {with_means({0, 0, 1}), with_means({1, 2, 0}),
                                  with_means({2, 4, 1}), with_means({3, 7, 0})};
  Rng rng(1);
  // fitting before the encoder can describe leaves the descriptors raw
  EXPECT_TRUE(source.fit_to_container(pointers_to(inds)));
  EXPECT_FALSE(source.statistics().fitted());
  source.learn(pointers_to(inds), rng);
  ASSERT_TRUE(source.ready());
  source.fit_to_container(pointers_to(inds));
  ASSERT_TRUE(source.statistics().fitted());
  const RowMatrix z = source.describe(pointers_to(inds));
  EXPECT_NEAR(z.col(0).mean(), 0.0, 1e-12);
  EXPECT_NEAR(std::sqrt(z.col(0).squaredNorm() / 4), 1.0, 1e-12);
  source.learn(pointers_to(inds), rng);
  EXPECT_FALSE(source.statistics().fitted());
}

TEST(DescriptorNormalisationTest, SourcesWithoutStatisticsReportNoChange) {
  std::vector<Individual> inds = {with_means({1, 2})};
  MeanStreamDescriptors means(2, 1);
  EXPECT_FALSE(means.fit_to_container(pointers_to(inds)));
}

LoopConfig loop_config() {
  LoopConfig c;
  c.batch_size = 32;
  c.genome_size = testing::kSyntheticGenes;
  c.size_control.target = 150;
  c.size_control.alpha = 1e-4;
  c.seed = 11;
  return c;
}

TEST(DescriptorNormalisationTest, TheLoopDescribesOffspringAgainstTheContainerTheyEnter) {
  testing::SyntheticScorer scorer;
  EuclideanMetric euclid;
  NormalisedDescriptors source(std::make_unique<MeanStreamDescriptors>(testing::kSyntheticStreams,
                                                                       testing::kSyntheticSamples));
  MeanStreamDescriptors raw(testing::kSyntheticStreams, testing::kSyntheticSamples);
  QdLoop loop(loop_config(), scorer, source, euclid);
  for (int i = 0; i < 4; ++i) loop.step();
  // the container before the next iteration's insertion, and its raw statistics by hand
  const RowMatrix before = raw.describe(pointers_to(loop.archive().elites()));
  const Eigen::RowVectorXd mean = before.colwise().mean();
  const Eigen::RowVectorXd std =
      ((before.rowwise() - mean).colwise().squaredNorm() / double(before.rows())).cwiseSqrt();
  std::vector<std::int64_t> ids_before;
  for (const auto& e : loop.archive().elites()) ids_before.push_back(e.id);
  ASSERT_FALSE(loop.step().refilled);
  int checked = 0;
  for (std::size_t slot = 0; slot < loop.archive().size(); ++slot) {
    const Individual& e = loop.archive().elite(slot);
    if (std::find(ids_before.begin(), ids_before.end(), e.id) != ids_before.end()) continue;
    const RowMatrix r = raw.describe({&e});
    for (int k = 0; k < r.cols(); ++k) {
      EXPECT_NEAR(loop.archive().descriptors()(slot, k), (r(0, k) - mean(k)) / std(k), 1e-9);
    }
    ++checked;
  }
  EXPECT_GT(checked, 0) << "no offspring entered";
}

TEST(DescriptorNormalisationTest, ARefillReDescribesTheContainerAgainstItself) {
  testing::SyntheticScorer scorer;
  EuclideanMetric euclid;
  NormalisedDescriptors source(std::make_unique<MeanStreamDescriptors>(testing::kSyntheticStreams,
                                                                       testing::kSyntheticSamples));
  QdLoop loop(loop_config(), scorer, source, euclid);
  for (int i = 0; i < 5; ++i) loop.step();
  // a threshold of 0 keeps every elite, so the refilled container is z-scored exactly
  loop.archive().set_threshold(0);
  EXPECT_EQ(loop.redescribe_and_refill(), 0u);
  const auto d = loop.archive().descriptors();
  const double n = static_cast<double>(d.rows());
  for (int k = 0; k < d.cols(); ++k) {
    EXPECT_NEAR(d.col(k).mean(), 0.0, 1e-9);
    EXPECT_NEAR(std::sqrt((d.col(k).array() - d.col(k).mean()).square().sum() / n), 1.0, 1e-9);
  }
}

TEST(DescriptorNormalisationTest, TheBufferFollowsEveryChangeOfTheStatistics) {
  testing::SyntheticScorer scorer;
  scorer.use_fitness = false;
  NormalisedDescriptors source(
      std::make_unique<LearnedDescriptors>(std::make_unique<PcaEncoder>(20, PcaConfig{2, true})));
  RelevanceBuffer buffer(5);
  RelevanceMetric metric(buffer, 3);
  testing::LowestFirstCoordinate solver;
  QdLoop loop(loop_config(), scorer, source, metric);
  loop.use_relevance(solver, buffer, 10);
  for (int i = 0; i <= 11; ++i) loop.step();
  ASSERT_EQ(buffer.size(), 3u);
  // iteration 12 describes its offspring with the statistics of the container at its start
  // (by hand here); the buffer must be re-described with them, not left as pushed at 10
  FeatureScaling at_12;
  at_12.fit(source.raw().describe(pointers_to(loop.archive().elites())), 0.0);
  const RowMatrix pushed = buffer.descriptors();
  loop.step();
  const RowMatrix expected = at_12.apply(source.raw().describe(pointers_to(buffer.members())));
  EXPECT_LT((expected - buffer.descriptors()).norm(), 1e-9);
  EXPECT_GT((pushed - buffer.descriptors()).norm(), 1e-6) << "the statistics did not move";
}

}  // namespace
}  // namespace ruda
