#include "engine/servo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>

#include "engine/episode.h"
#include "engine/random_genomes.h"
#include "engine/servo_step.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

std::string hexapod_xml() {
  std::ifstream in(default_model_path());
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string error_of(const std::string& xml) {
  try {
    ModelPtr m = load_model_from_string(xml);
    make_episode_plan(m.get());
  } catch (const MujocoError& e) {
    return e.what();
  }
  return "";
}

// the hexapod with its torso's mass replaced (a load the legs can or cannot carry)
ModelPtr hexapod_with_torso_mass(double kg) {
  return load_model_from_string(std::regex_replace(hexapod_xml(), std::regex("mass=\"0.6791\""),
                                                   "mass=\"" + std::to_string(kg) + "\""));
}

TEST(ServoTest, ParametersComeFromTheModel) {
  const mjModel* m = testing::hexapod_model();
  const ServoParameters s = find_servo(m, find_hexapod_layout(m));
  EXPECT_DOUBLE_EQ(s.step_fraction, 1 / std::numbers::pi);
  for (int k = 0; k < kServos; ++k) {
    EXPECT_EQ(s.velocity_lo[k], -5.0);
    EXPECT_EQ(s.velocity_hi[k], 5.0);
    EXPECT_EQ(s.force_lo[k], -4.0);
    EXPECT_EQ(s.force_hi[k], 4.0);
  }
}

TEST(ServoTest, CommandCorrectsItsFractionOfTheErrorPerStepWithinTheVelocityLimits) {
  const mjModel* m = testing::hexapod_model();
  const ServoParameters s = find_servo(m, find_hexapod_layout(m));
  std::vector<double> qpos(m->nq, 0.0), ctrl(m->nu, 0.0);
  std::array<double, kServos> targets{};
  const double dt = 0.005;
  targets[0] = 0.001;  // small error: proportional
  targets[1] = 1.0;    // large error: clipped to +5 rad/s
  targets[2] = -1.0;   // clipped to -5 rad/s
  qpos[s.qpos[3]] = 0.2;
  targets[3] = 0.2;  // on target: no motion
  servo_commands(s, targets.data(), qpos.data(), dt, ctrl.data());
  EXPECT_DOUBLE_EQ(ctrl[s.actuator[0]], 0.001 / (std::numbers::pi * dt));
  EXPECT_EQ(ctrl[s.actuator[1]], 5.0);
  EXPECT_EQ(ctrl[s.actuator[2]], -5.0);
  EXPECT_EQ(ctrl[s.actuator[3]], 0.0);
}

TEST(ServoTest, ModelWithoutTheServoIsAnErrorNamingWhatIsMissing) {
  const std::string xml = hexapod_xml();
  EXPECT_NE(error_of(std::regex_replace(xml, std::regex("servo_step_fraction"), "other"))
                .find("servo_step_fraction"),
            std::string::npos);
  EXPECT_NE(
      error_of(std::regex_replace(xml, std::regex("data=\"0.3183098861837907\""), "data=\"1.5\""))
          .find("outside (0, 1]"),
      std::string::npos);
  EXPECT_EQ(error_of(std::regex_replace(xml, std::regex("<velocity name=\"knee_2\""),
                                        "<position name=\"knee_2\"")),
            "actuator 'knee_2' is not a velocity servo (<velocity kv=\"...\"> on its joint)");
  EXPECT_NE(error_of(std::regex_replace(xml, std::regex("frictionloss=\"4\""), ""))
                .find("needs frictionloss > 0"),
            std::string::npos);
  EXPECT_NE(
      error_of(std::regex_replace(xml, std::regex("forcerange=\"-4 4\""), "forcerange=\"-3 4\""))
          .find("symmetric forcerange"),
      std::string::npos);
  EXPECT_NE(
      error_of(std::regex_replace(xml, std::regex(" forcerange=\"-4 4\""), "")).find("forcerange"),
      std::string::npos);
  EXPECT_NE(
      error_of(std::regex_replace(xml, std::regex("integrator=\"Euler\""), "integrator=\"RK4\""))
          .find("integrator=\"Euler\""),
      std::string::npos);
}

// steps the hexapod from its initial pose with every joint commanded at +-5 rad/s, flipping
// direction every 0.1 s, and checks the servo's bounds at every step
struct BoundsSeen {
  double speed = 0;    // largest |qdot|
  double torque = 0;   // largest |actuator force|
  long saturated = 0;  // joint-steps at the effort limit
  long backdriven_steps = 0;
};
BoundsSeen drive_at_full_speed(const mjModel* m, int steps) {
  const EpisodePlan plan = make_episode_plan(m);
  DataPtr d = make_data(m);
  mj_resetData(m, d.get());
  ServoWorkspace w;
  BoundsSeen seen;
  for (int step = 0; step < steps; ++step) {
    const double v = (step / 20) % 2 ? -5.0 : 5.0;
    for (int k = 0; k < kServos; ++k) d->ctrl[plan.servo.actuator[k]] = k % 3 == 1 ? -v : v;
    servo_step(m, d.get(), plan.servo, w);
    for (int k = 0; k < kServos; ++k) {
      const double f = d->actuator_force[plan.servo.actuator[k]];
      seen.torque = std::max(seen.torque, std::abs(f));
      seen.speed = std::max(seen.speed, std::abs(d->qvel[plan.servo.qvel[k]]));
      seen.saturated += std::abs(f) >= 4.0 - 1e-9;
    }
  }
  seen.backdriven_steps = w.backdriven_steps;
  return seen;
}

TEST(ServoTest, JointsKeepToTheVelocityAndEffortLimitsUnderLoad) {
  // the robot as built: landing and pushing itself around at full speed
  BoundsSeen seen = drive_at_full_speed(testing::hexapod_model(), 600);
  EXPECT_LE(seen.speed, 5.25);
  EXPECT_LE(seen.torque, 4.0);
  EXPECT_GT(seen.saturated, 0) << "full-speed reversals must reach the effort limit";
}

TEST(ServoTest, ALoadBeyondTheEffortLimitBackDrivesTheJointsAtExactlyThatEffort) {
  // a 40 kg torso: the legs cannot carry it, every servo that holds it sits at 4 N·m, and the
  // joints it folds are back-driven past their velocity limit: no velocity-limit constraint
  // holds them, as in the lab's DART 6.9 (servo_step.h)
  ModelPtr heavy = hexapod_with_torso_mass(40);
  BoundsSeen seen = drive_at_full_speed(heavy.get(), 200);
  EXPECT_LE(seen.torque, 4.0);
  EXPECT_GT(seen.saturated, 200);
  EXPECT_GT(seen.speed, 5.25);
  EXPECT_GT(seen.backdriven_steps, 0);
}

TEST(ServoTest, FreeJointsReachTheirCommandInOneStep) {
  // in free fall nothing loads the joints: one step takes each from rest to its command
  const mjModel* m = testing::hexapod_model();
  const EpisodePlan plan = make_episode_plan(m);
  DataPtr d = make_data(m);
  mj_resetData(m, d.get());
  d->qpos[plan.layout.root_qpos + 2] = 2.0;  // far above the floor
  ServoWorkspace w;
  for (int k = 0; k < kServos; ++k) d->ctrl[plan.servo.actuator[k]] = 0.5;
  servo_step(m, d.get(), plan.servo, w);
  for (int k = 0; k < kServos; ++k) {
    EXPECT_NEAR(d->qvel[plan.servo.qvel[k]], 0.5, 0.001);  // 99.9 %: solimpfriction's 0.999
    EXPECT_LT(std::abs(d->actuator_force[plan.servo.actuator[k]]), 4.0);
  }
}

TEST(ServoTest, RandomControllersKeepToTheEffortLimitAndReachTheVelocityLimit) {
  const mjModel* m = testing::hexapod_model();
  const EpisodePlan plan = make_episode_plan(m);
  DataPtr d = make_data(m);
  for (const Genome& g : random_genomes(7, 20)) {
    EvaluationResult r = run_episode(m, plan, d.get(), g, 0);
    ASSERT_TRUE(r.valid()) << r.reason;
    EXPECT_LE(r.max_joint_torque, 4.0);
    EXPECT_GT(r.max_joint_torque, 1.0);
    // commanded at most 5 rad/s; loads (landing, pushing) can back-drive a joint past that
    EXPECT_GT(r.max_joint_speed, 4.0);
    EXPECT_LT(r.max_joint_speed, 30.0);
  }
}

}  // namespace
}  // namespace ruda
