#include "engine/batch_evaluator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <random>

#include "engine/controller.h"
#include "engine/random_genomes.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

using testing::hexapod_model;
using testing::results_identical;

TEST(BatchEvaluatorTest, ResultsAreIdenticalWithOneAndTwoThreadsAndInShuffledOrder) {
  std::vector<Genome> genomes = random_genomes(21, 12);
  BatchEvaluator one(hexapod_model(), 1), two(hexapod_model(), 2);
  std::vector<EvaluationResult> a = one.evaluate(genomes);
  std::vector<EvaluationResult> b = two.evaluate(genomes);

  std::vector<size_t> order(genomes.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), std::mt19937(5));
  std::vector<Genome> shuffled;
  for (size_t i : order) shuffled.push_back(genomes[i]);
  std::vector<EvaluationResult> c = two.evaluate(shuffled);

  for (size_t i = 0; i < genomes.size(); ++i) {
    EXPECT_EQ(a[i].index, static_cast<long>(i));
    EXPECT_TRUE(results_identical(a[i], b[i])) << "genome " << i;
  }
  for (size_t k = 0; k < order.size(); ++k) {
    EXPECT_TRUE(results_identical(c[k], a[order[k]])) << "shuffled position " << k;
  }
}

TEST(BatchEvaluatorTest, ConsumerSeesEveryResultExactlyOnceWhileWorkersRun) {
  BatchEvaluator ev(hexapod_model(), 2);
  for (int batch = 0; batch < 3; ++batch) {
    std::vector<Genome> genomes = random_genomes(batch, 9);
    ev.submit(genomes);
    std::vector<int> seen(genomes.size(), 0);
    EvaluationResult r;
    while (ev.next(r)) {
      ASSERT_GE(r.index, 0);
      ASSERT_LT(r.index, static_cast<long>(genomes.size()));
      ++seen[r.index];
    }
    for (int s : seen) EXPECT_EQ(s, 1);
    EXPECT_FALSE(ev.next(r));
  }
}

TEST(BatchEvaluatorTest, InvalidGenomesDoNotStopTheBatch) {
  std::vector<Genome> genomes = random_genomes(8, 6);
  genomes[1][5] = std::numeric_limits<double>::quiet_NaN();
  genomes[4].resize(100);
  BatchEvaluator ev(hexapod_model(), 2);
  std::vector<EvaluationResult> r = ev.evaluate(genomes);
  ASSERT_EQ(r.size(), genomes.size());
  EXPECT_EQ(r[1].status, Status::kBadGenome);
  EXPECT_EQ(r[4].status, Status::kBadGenome);
  for (int i : {0, 2, 3, 5}) EXPECT_TRUE(r[i].valid()) << r[i].reason;
}

TEST(BatchEvaluatorTest, EmptyBatchAndResubmissionRules) {
  BatchEvaluator ev(hexapod_model(), 2);
  EXPECT_TRUE(ev.evaluate({}).empty());
  std::vector<Genome> genomes = random_genomes(2, 2);
  ev.submit(genomes);
  EXPECT_THROW(ev.submit(genomes), std::logic_error);
  EvaluationResult r;
  while (ev.next(r)) {
  }
  EXPECT_EQ(ev.evaluate(genomes).size(), 2u);
}

}  // namespace
}  // namespace ruda
