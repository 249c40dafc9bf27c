#include "qd/relevance.h"

#include <gtest/gtest.h>

#include <limits>

#include "qd/archive.h"
#include "qd/rng.h"

namespace ruda {
namespace {

Individual tagged(std::int64_t id) {
  Individual ind;
  ind.id = id;
  return ind;
}

TEST(RelevanceBufferTest, IsCircularAndOverwritesTheOldest) {
  RelevanceBuffer buffer(3);
  for (int i = 0; i < 5; ++i) buffer.push(tagged(i), Eigen::Vector2d(i, 0));
  ASSERT_EQ(buffer.size(), 3u);
  // slots: 3, 4, 2 (0 and 1 overwritten); next to go is slot 2
  EXPECT_EQ(buffer.members()[0].id, 3);
  EXPECT_EQ(buffer.members()[1].id, 4);
  EXPECT_EQ(buffer.members()[2].id, 2);
  EXPECT_EQ(buffer.next(), 2u);
  EXPECT_EQ(buffer.descriptors()(1, 0), 4.0);
}

TEST(RelevanceMetricTest, MatchesHandComputedValues) {
  RelevanceBuffer buffer(10);
  buffer.push(tagged(0), Eigen::Vector2d(0, 0));
  buffer.push(tagged(1), Eigen::Vector2d(2, 0));
  buffer.push(tagged(2), Eigen::Vector2d(0, 4));
  RelevanceMetric metric(buffer, 2);
  // from (1, 0): nearest members at 1 and 1 -> relevance 1
  EXPECT_DOUBLE_EQ(metric.relevance(Eigen::Vector2d(1, 0)), 1.0);
  // from (0, 1): at 1 and sqrt(5) -> 2 / (1 + sqrt 5)
  EXPECT_DOUBLE_EQ(metric.relevance(Eigen::Vector2d(0, 1)), 2 / (1 + std::sqrt(5.0)));
  // distances are Euclidean times the relevance of the point they are seen from
  RowMatrix points(2, 2);
  points << 1, 0, 4, 4;
  Eigen::VectorXd out;
  metric.distances_from(Eigen::Vector2d(0, 1), points, out);
  EXPECT_DOUBLE_EQ(out[0], std::sqrt(2.0) * 2 / (1 + std::sqrt(5.0)));
  EXPECT_DOUBLE_EQ(out[1], 5.0 * 2 / (1 + std::sqrt(5.0)));
}

TEST(RelevanceMetricTest, EmptyBufferIsEuclidean) {
  RelevanceBuffer buffer;
  RelevanceMetric metric(buffer);
  EXPECT_EQ(metric.relevance(Eigen::Vector2d(3, 3)), 1.0);
}

TEST(RelevanceMetricTest, ArchiveGrowsDenserNearTheBuffer) {
  // random points on a line; the buffer sits at x = 0: near it, distances look larger, so more
  // elites are kept there than far away, where a Euclidean archive keeps as many
  RelevanceBuffer buffer(5);
  for (int i = 0; i < 5; ++i) buffer.push(tagged(i), Eigen::Vector2d(0.01 * i, 0));
  RelevanceMetric relevance(buffer, 5);
  Archive a({0.1, 3}, &relevance, 1.0);
  Rng rng(4);
  for (int i = 0; i < 2000; ++i) a.add(tagged(i), Eigen::Vector2d(rng.uniform(-2, 2), 0));
  int near = 0, far = 0;
  for (Eigen::Index i = 0; i < a.descriptors().rows(); ++i) {
    const double x = a.descriptors()(i, 0);
    near += std::abs(x) < 0.5;
    far += std::abs(x) > 1.5;
  }
  EXPECT_GT(near, 2 * far);
}

// the add rule as first written, three full passes per candidate and every relevance computed
// afresh: the archive's single pass and cached stretches must decide exactly as it does
struct ReferenceArchive {
  const Metric& metric;
  double threshold, epsilon = 0.1;
  int k = 4;
  std::vector<Eigen::VectorXd> points;
  std::vector<std::int64_t> ids;

  double novelty(const Eigen::VectorXd& from, std::ptrdiff_t exclude) const {
    Eigen::VectorXd d;
    metric.distances_from(from, rows(), d);
    if (exclude >= 0) d[exclude] = std::numeric_limits<double>::infinity();
    const Eigen::Index n = d.size() - (exclude >= 0 ? 1 : 0);
    if (n <= 0) return 0;
    const Eigen::Index kk = std::min<Eigen::Index>(k, n);
    std::nth_element(d.data(), d.data() + (kk - 1), d.data() + d.size());
    double sum = 0;
    for (Eigen::Index i = 0; i < kk; ++i) sum += d[i];
    return sum / kk;
  }
  RowMatrix rows() const {
    RowMatrix r(static_cast<Eigen::Index>(points.size()), 2);
    for (std::size_t i = 0; i < points.size(); ++i) r.row(i) = points[i].transpose();
    return r;
  }
  AddStatus add(std::int64_t id, const Eigen::VectorXd& p) {
    if (points.empty()) {
      points.push_back(p);
      ids.push_back(id);
      return AddStatus::kAdded;
    }
    Eigen::VectorXd d;
    metric.distances_from(p, rows(), d);
    Eigen::Index nn = 0, second = -1;
    for (Eigen::Index i = 1; i < d.size(); ++i) {
      if (d[i] < d[nn]) {
        second = nn;
        nn = i;
      } else if (second < 0 || d[i] < d[second]) {
        second = i;
      }
    }
    if (d[nn] > threshold) {
      points.push_back(p);
      ids.push_back(id);
      return AddStatus::kAdded;
    }
    if (second >= 0 && d[second] < (1 - epsilon) * threshold) return AddStatus::kRejected;
    if (!(novelty(p, -1) > novelty(points[nn], nn))) return AddStatus::kRejected;
    points[nn] = p;
    ids[nn] = id;
    return AddStatus::kReplaced;
  }
};

TEST(RelevanceMetricTest, CachedStretchesDecideAsRecomputingEveryRelevance) {
  RelevanceBuffer buffer(6);
  RelevanceMetric relevance(buffer, 3);
  Archive archive({0.1, 4}, &relevance, 0.15);
  ReferenceArchive reference{relevance, 0.15, 0.1, 4, {}, {}};
  Rng rng(9);
  int replaced = 0;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::VectorXd p = Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-1, 1));
    // the buffer moves every 50 candidates: every cached stretch goes stale
    if (i % 50 == 49) buffer.push(tagged(i), Eigen::Vector2d(rng.uniform(-1, 1), 0));
    const double novelty_before = archive.novelty(p);
    double novelty = -1;
    const AddStatus status = archive.add(tagged(i), p, &novelty);
    ASSERT_EQ(status, reference.add(i, p)) << "candidate " << i;
    ASSERT_EQ(novelty, novelty_before) << "candidate " << i;
    replaced += status == AddStatus::kReplaced;
  }
  ASSERT_EQ(archive.size(), reference.points.size());
  for (std::size_t i = 0; i < archive.size(); ++i) {
    EXPECT_EQ(archive.elite(i).id, reference.ids[i]);
    EXPECT_EQ(archive.descriptors().row(i).transpose(), reference.points[i]);
  }
  EXPECT_GT(replaced, 10);  // the competition, where the cache is read, was exercised
}

TEST(RelevanceBufferTest, EveryChangeMovesItsRevision) {
  RelevanceBuffer buffer(2);
  std::uint64_t last = buffer.revision();
  buffer.push(tagged(1), Eigen::Vector2d(0, 0));
  EXPECT_GT(buffer.revision(), last);
  last = buffer.revision();
  Individual member = tagged(2);
  member.observation = {1, 2};
  buffer.restore({member}, RowMatrix::Zero(1, 2), 1);
  EXPECT_GT(buffer.revision(), last);
  last = buffer.revision();
  MeanStreamDescriptors source(2, 1);
  buffer.redescribe(source);
  EXPECT_GT(buffer.revision(), last);
}

}  // namespace
}  // namespace ruda
