#include "engine/bench/servo_accuracy.h"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <string>

#include "engine/mujoco_model.h"
#include "engine/random_genomes.h"
#include "engine/servo.h"
#include "tests/engine/test_models.h"
#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

// the hexapod with the solver started where MuJoCo starts it (servo_warm_start 0)
ModelPtr hexapod_without_warm_start() {
  std::ifstream in(default_model_path());
  const std::string xml{std::istreambuf_iterator<char>(in), {}};
  return load_model_from_string(std::regex_replace(
      xml, std::regex("<custom>"), "<custom><numeric name=\"servo_warm_start\" data=\"0\"/>"));
}

TEST(ServoAccuracyTest, TheServoKeepsItsLimitsAndTracksItsCommands) {
  const ServoAccuracy a = measure_servo_accuracy(testing::hexapod_model(), random_genomes(3, 8), 2);
  EXPECT_EQ(a.episodes, 8);
  EXPECT_EQ(a.steps, 8 * 600);
  EXPECT_LE(a.max_force, 4.0);
  EXPECT_GT(a.max_force, 3.99);  // random controllers reach the effort limit
  EXPECT_LE(a.max_command, 5.0);
  EXPECT_GT(a.unsaturated_share, 0.8);
  // the row reaches 99.9 % of a command a step: a few mrad/s left on average
  EXPECT_GT(a.tracking_mean, 0);
  EXPECT_LT(a.tracking_mean, 0.02);
  EXPECT_LE(a.tracking_p99, a.tracking_max);
  EXPECT_GT(a.solver_iterations, 1);
  ASSERT_EQ(a.final_x.size(), 8u);
}

TEST(ServoAccuracyTest, TheFiguresDoNotDependOnTheThreadCount) {
  const auto genomes = random_genomes(5, 6);
  const ServoAccuracy one = measure_servo_accuracy(testing::hexapod_model(), genomes, 1);
  const ServoAccuracy two = measure_servo_accuracy(testing::hexapod_model(), genomes, 2);
  EXPECT_TRUE(testing::same_bits(one.tracking_mean, two.tracking_mean));
  EXPECT_TRUE(testing::same_bits(one.tracking_p99, two.tracking_p99));
  EXPECT_EQ(one.solver_iterations, two.solver_iterations);
  EXPECT_EQ(one.final_x, two.final_x);
  EXPECT_EQ(one.mean_duty, two.mean_duty);
}

TEST(ServoAccuracyTest, StartingAtTheCommandsHalvesTheSolversWorkAndKeepsTheServo) {
  ModelPtr cold = hexapod_without_warm_start();
  const mjModel* m = cold.get();
  ASSERT_FALSE(find_servo(m, find_hexapod_layout(m)).warm_start);
  const auto genomes = random_genomes(7, 8);
  const ServoAccuracy warm = measure_servo_accuracy(testing::hexapod_model(), genomes, 2);
  const ServoAccuracy before = measure_servo_accuracy(m, genomes, 2);
  EXPECT_LT(warm.solver_iterations, 0.6 * before.solver_iterations);
  // the same servo: limits, how often it is within its effort, how well it tracks
  EXPECT_LE(before.max_force, 4.0);
  EXPECT_NEAR(warm.unsaturated_share, before.unsaturated_share, 0.01);
  EXPECT_NEAR(warm.tracking_mean, before.tracking_mean, 0.1 * before.tracking_mean);
}

TEST(ServoAccuracyTest, AWarmStartNumericOtherThanZeroOrOneIsRefused) {
  std::ifstream in(default_model_path());
  const std::string xml{std::istreambuf_iterator<char>(in), {}};
  ModelPtr m = load_model_from_string(std::regex_replace(
      xml, std::regex("<custom>"), "<custom><numeric name=\"servo_warm_start\" data=\"2\"/>"));
  EXPECT_EQ(testing::error_message<MujocoError>(
                [&] { find_servo(m.get(), find_hexapod_layout(m.get())); }),
            "numeric 'servo_warm_start' must hold one value, 0 or 1");
}

}  // namespace
}  // namespace ruda
