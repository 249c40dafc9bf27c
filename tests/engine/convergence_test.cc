#include "engine/bench/convergence.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "engine/mujoco_model.h"
#include "engine/util/kolmogorov_smirnov.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

// a row's KS p-values and critical value are those of its statistics and valid counts
void expect_ks_of_counts(const ConvergenceRow& r, int controllers) {
  const std::size_t n = controllers - r.invalid;
  EXPECT_DOUBLE_EQ(r.ks_distance_p, ks_p_value(r.ks_distance, n, n));
  EXPECT_DOUBLE_EQ(r.ks_duty_p, ks_p_value(r.ks_duty, n, n));
  EXPECT_DOUBLE_EQ(r.ks_critical, ks_critical_value(n, n));
}

TEST(ConvergenceStudyTest, TheReferenceTimestepAgainstItselfHasNoErrorAndFullAgreement) {
  double last_progress = 0;
  const ConvergenceStudy s = run_convergence_study(testing::hexapod_model(), {0.005, 0.01}, 0.005,
                                                   6, 3, 2, [&](double f) { last_progress = f; });
  EXPECT_DOUBLE_EQ(last_progress, 1);
  EXPECT_EQ(s.controllers, 6);
  EXPECT_EQ(s.reference_invalid, 0);
  // neutral control stands the robot at its settling height at every timestep
  EXPECT_NEAR(s.reference_standing_height, 0.1353, 0.002);
  EXPECT_DOUBLE_EQ(s.floor.timestep, 0.0025);
  ASSERT_EQ(s.rows.size(), 2u);

  // the same controllers at the same timestep: the same episodes, so nothing differs
  const ConvergenceRow& same = s.rows[0];
  EXPECT_DOUBLE_EQ(same.timestep, 0.005);
  EXPECT_DOUBLE_EQ(same.xy_early.p90, 0);
  EXPECT_DOUBLE_EQ(same.xy.p90, 0);
  EXPECT_DOUBLE_EQ(same.yaw.p90, 0);
  EXPECT_DOUBLE_EQ(same.duty.p90, 0);
  EXPECT_DOUBLE_EQ(same.ks_distance, 0);
  EXPECT_DOUBLE_EQ(same.ks_distance_p, 1);
  EXPECT_DOUBLE_EQ(same.standing_height, s.reference_standing_height);

  // a coarser step and the floor row (half the reference) differ, by rounding at least
  for (const ConvergenceRow* r : {&s.rows[1], &s.floor}) {
    EXPECT_GT(r->xy.p90, 0);
    EXPECT_GT(r->steps_per_s, 0);
    EXPECT_NEAR(r->standing_height, s.reference_standing_height, 0.002);
    expect_ks_of_counts(*r, 6);
  }
  expect_ks_of_counts(same, 6);

  const nlohmann::json j = s;
  EXPECT_DOUBLE_EQ(j["rows"][1]["ks_critical_5pct"].get<double>(), ks_critical_value(6, 6));
  EXPECT_DOUBLE_EQ(j["floor"]["ks_duty_p"].get<double>(), s.floor.ks_duty_p);
}

TEST(ConvergenceStudyTest, ATimestepThatDoesNotDivideTheControlPeriodIsRefused) {
  EXPECT_THROW(run_convergence_study(testing::hexapod_model(), {0.003}, 0.005, 2, 3, 1),
               MujocoError);
}

}  // namespace
}  // namespace ruda
