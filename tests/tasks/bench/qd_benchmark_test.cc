#include "tasks/bench/qd_benchmark.h"

#include <gtest/gtest.h>

namespace ruda {
namespace {

// a report as the benchmark leaves it: 2 threads at 50 evaluations/s (40 ms an evaluation on
// one core), 10 ms of archive an iteration, 100 s of encoder over 1000 iterations
QdBenchmarkReport measured() {
  QdBenchmarkReport r;
  r.threads = 2;
  r.evals_per_s = 50;
  r.offspring = 128;
  r.iterations = 1000;
  r.archive_s = 10;
  r.encoder_s = 100;
  return r;
}

TEST(QdBenchmarkTest, OneRunScalesUntilTheBatchIsSpentThenStops) {
  const auto rows = project_scaling(measured(), {2, 32, 128, 512});
  // 2 cores: 64 rounds of 40 ms an iteration
  EXPECT_DOUBLE_EQ(rows[0].run_s, 1000 * (64 * 0.04 + 0.01) + 100);
  EXPECT_DOUBLE_EQ(rows[1].run_s, 1000 * (4 * 0.04 + 0.01) + 100);
  EXPECT_DOUBLE_EQ(rows[2].run_s, 1000 * (0.04 + 0.01) + 100);
  // past the batch a run cannot go faster: its serial part is what is left
  EXPECT_DOUBLE_EQ(rows[3].run_s, rows[2].run_s);
  EXPECT_DOUBLE_EQ(rows[2].serial_share, 110 / rows[2].run_s);
}

TEST(QdBenchmarkTest, TheProtocolSharesTheCoresBetweenRuns) {
  const auto rows = project_scaling(measured(), {2, 512, 19200}, 150);
  // 2 cores: one run after the other, or two at once on one core each: the same wall time
  // less the serial part that two runs overlap, so two at once
  EXPECT_EQ(rows[0].runs_at_once, 2);
  EXPECT_DOUBLE_EQ(rows[0].protocol_s, 75 * (1000 * (128 * 0.04 + 0.01) + 100));
  // enough cores for every run's whole batch at once: the protocol takes one run's time
  EXPECT_EQ(rows[2].runs_at_once, 150);
  EXPECT_EQ(rows[2].cores_per_run, 128);
  EXPECT_DOUBLE_EQ(rows[2].protocol_s, rows[2].run_s);
  // never slower than running the runs one after the other on all the cores
  EXPECT_LE(rows[1].protocol_s, 150 * rows[1].run_s);
}

}  // namespace
}  // namespace ruda
