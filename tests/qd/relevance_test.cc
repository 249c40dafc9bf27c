#include "qd/relevance.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace ruda
