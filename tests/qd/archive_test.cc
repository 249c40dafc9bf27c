#include "qd/archive.h"

#include <gtest/gtest.h>

namespace ruda {
namespace {

Eigen::VectorXd point(double x, double y) { return Eigen::Vector2d(x, y); }

Individual with_fitness(double f, std::int64_t id = 0) {
  Individual ind;
  ind.fitness = f;
  ind.id = id;
  return ind;
}

class ArchiveTest : public ::testing::Test {
 protected:
  EuclideanMetric euclid;
  ArchiveConfig config{0.1, 2};
};

TEST_F(ArchiveTest, AddsCandidateFartherThanThresholdFromEveryElite) {
  Archive a(config, &euclid, 1.0);
  EXPECT_EQ(a.add(with_fitness(0), point(0, 0)), AddStatus::kAdded);
  EXPECT_EQ(a.add(with_fitness(0), point(1.01, 0)), AddStatus::kAdded);
  EXPECT_EQ(a.size(), 2u);
  EXPECT_EQ(a.descriptors()(1, 0), 1.01);
}

TEST_F(ArchiveTest, RejectsCandidateNearSecondNeighbour) {
  Archive a(config, &euclid, 1.0);
  a.add(with_fitness(0), point(0, 0));
  a.add(with_fitness(0), point(1.5, 0));
  // nearest 0.7 < l, second 0.8 < (1 - eps) l = 0.9: rejected however fit
  EXPECT_EQ(a.add(with_fitness(100), point(0.7, 0)), AddStatus::kRejected);
  EXPECT_EQ(a.size(), 2u);
}

// three elites: A at the origin, B and C 1.2 away from it (l = 1)
void add_three(Archive& a, double fitness) {
  a.add(with_fitness(fitness, 1), point(0, 0));
  a.add(with_fitness(fitness, 2), point(1.2, 0));
  a.add(with_fitness(fitness, 3), point(0, 1.2));
}

TEST_F(ArchiveTest, ReplacesNearestWhenCandidateEpsilonDominatesIt) {
  Archive a(config, &euclid, 1.0);
  add_three(a, 1.0);
  ASSERT_EQ(a.size(), 3u);
  // nearest A at 0.71 (< l), second at 1.77 (> 0.9 l); novelty 1.24 against A's 1.2, fitter
  EXPECT_EQ(a.add(with_fitness(2.0, 4), point(-0.5, -0.5)), AddStatus::kReplaced);
  EXPECT_EQ(a.size(), 3u);
  EXPECT_EQ(a.elite(0).id, 4);
  EXPECT_EQ(a.descriptors()(0, 0), -0.5);
}

TEST_F(ArchiveTest, KeepsNearestWhenCandidateDoesNotDominate) {
  Archive a(config, &euclid, 1.0);
  add_three(a, 1.0);
  // as novel, but less fit than (1 - eps) f_nn
  EXPECT_EQ(a.add(with_fitness(0.5, 4), point(-0.5, -0.5)), AddStatus::kRejected);
  EXPECT_EQ(a.elite(0).id, 1);
}

TEST(EpsilonDominanceTest, FollowsTheRuleAtItsEdges) {
  // equal on both: the strict third condition fails
  EXPECT_FALSE(epsilon_dominates(1.0, 1.0, 1.0, 1.0, 0.1));
  // slightly less fit (within eps) but much more novel: dominates
  EXPECT_TRUE(epsilon_dominates(2.0, 0.95, 1.0, 1.0, 0.1));
  // beyond the eps slack on fitness: does not
  EXPECT_FALSE(epsilon_dominates(2.0, 0.89, 1.0, 1.0, 0.1));
  // negative fitness: the slack is (1 + eps) f_nn, i.e. -1.1 is acceptable against -1
  EXPECT_TRUE(epsilon_dominates(2.0, -1.05, 1.0, -1.0, 0.1));
  EXPECT_FALSE(epsilon_dominates(2.0, -1.2, 1.0, -1.0, 0.1));
  // the trade-off: (f - f_nn)|nov_nn| > -(nov - nov_nn)|f_nn|
  EXPECT_FALSE(epsilon_dominates(0.95, 1.04, 1.0, 1.0, 0.1));  // 0.04 > 0.05 fails
  EXPECT_TRUE(epsilon_dominates(0.95, 1.06, 1.0, 1.0, 0.1));   // 0.06 > 0.05 holds
}

TEST_F(ArchiveTest, WithoutFitnessComparesNoveltyAlone) {
  Archive a(config, &euclid, 1.0);
  add_three(a, kNoFitness);
  // more novel than A (1.24 > 1.2): replaces it
  EXPECT_EQ(a.add(with_fitness(kNoFitness, 4), point(-0.5, -0.5)), AddStatus::kReplaced);
  EXPECT_EQ(a.elite(0).id, 4);
  // less novel than the new elite (0.91 < 1.77): rejected
  EXPECT_EQ(a.add(with_fitness(kNoFitness, 5), point(-0.3, -0.3)), AddStatus::kRejected);
  EXPECT_EQ(a.elite(0).id, 4);
}

// distances seen from a point scale with its first coordinate: an asymmetric metric
class ScaledByFromX : public Metric {
 public:
  double stretch(const Eigen::Ref<const Eigen::VectorXd>& from) const override { return from[0]; }
};

TEST_F(ArchiveTest, CustomMetricChangesDecisions) {
  ScaledByFromX metric;
  Archive euclidean(config, &euclid, 1.0), scaled(config, &metric, 1.0);
  for (Archive* a : {&euclidean, &scaled}) a->add(with_fitness(0), point(2, 0));
  // 0.8 away: too close in Euclidean terms (and no better), but seen from x = 2.8 it is 2.24 away
  EXPECT_EQ(euclidean.add(with_fitness(0), point(2.8, 0)), AddStatus::kRejected);
  EXPECT_EQ(scaled.add(with_fitness(0), point(2.8, 0)), AddStatus::kAdded);
}

TEST_F(ArchiveTest, AsymmetricMetricIsSeenFromTheCandidate) {
  ScaledByFromX metric;
  Archive a(config, &metric, 1.0);
  a.add(with_fitness(0), point(3, 0));
  // from (0.5, 0): 2.5 * 0.5 = 1.25 > l, added, although from (3, 0) it would be 7.5
  EXPECT_EQ(a.add(with_fitness(0), point(0.5, 0)), AddStatus::kAdded);
  // from (0.1, 0.1): nearest 0.1 * 0.447 < l; second 0.1 * 2.9 < 0.9: rejected
  EXPECT_EQ(a.add(with_fitness(0), point(0.1, 0.1)), AddStatus::kRejected);
}

TEST_F(ArchiveTest, NoveltyIsTheMeanDistanceToTheKNearest) {
  Archive a(config, &euclid, 0.1);
  for (double x : {0.0, 1.0, 3.0, 7.0}) a.add(with_fitness(0), point(x, 0));
  EXPECT_DOUBLE_EQ(a.novelty(point(0.5, 0)), 0.5);               // k = 2: 0.5 and 0.5
  EXPECT_DOUBLE_EQ(a.novelty(point(0, 0), 0), (1.0 + 3.0) / 2);  // itself excluded
}

TEST_F(ArchiveTest, RefillWithALargerThresholdThinsTheArchive) {
  Archive a(config, &euclid, 0.5);
  for (int i = 0; i < 10; ++i) a.add(with_fitness(i, i), point(i * 0.6, 0));
  ASSERT_EQ(a.size(), 10u);
  a.set_threshold(1.0);
  RowMatrix same = a.descriptors();
  std::size_t kept = a.refill(same);
  EXPECT_LT(kept, 10u);
  EXPECT_GE(kept, 5u);
  // additions are more than l apart and replacements at least (1 - eps) l from all but the one
  // they replace: survivors are at least (1 - eps) l apart
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE((a.descriptors().row(i) - a.descriptors().row(j)).norm(), 0.9);
}

TEST_F(ArchiveTest, RejectsDescriptorsOfTheWrongDimension) {
  Archive a(config, &euclid, 1.0);
  a.add(with_fitness(0), point(0, 0));
  EXPECT_THROW(a.add(with_fitness(0), Eigen::Vector3d(5, 5, 5)), std::invalid_argument);
}

}  // namespace
}  // namespace ruda
