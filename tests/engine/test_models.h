// Shared fixtures for engine tests: the project's hexapod and exact result comparison.
#pragma once

#include <gtest/gtest.h>

#include <cstring>

#include "engine/evaluation.h"
#include "engine/mujoco_model.h"

namespace ruda::testing {

// the hexapod from models/ (default_model_path finds it from the build tree), loaded once per
// test binary
inline const mjModel* hexapod_model() {
  static ModelPtr m = load_model(default_model_path());
  return m.get();
}

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// every recorded number of a and b is bitwise equal (index aside)
inline ::testing::AssertionResult results_identical(const EvaluationResult& a,
                                                    const EvaluationResult& b) {
  if (a.status != b.status) return ::testing::AssertionFailure() << "status differs";
  if (a.steps != b.steps) return ::testing::AssertionFailure() << "step count differs";
  if (std::memcmp(a.streams.data(), b.streams.data(), sizeof a.streams) != 0)
    return ::testing::AssertionFailure() << "streams differ";
  if (std::memcmp(&a.final_pose, &b.final_pose, sizeof(Pose)) != 0 ||
      std::memcmp(&a.final_pose_initial, &b.final_pose_initial, sizeof(Pose)) != 0)
    return ::testing::AssertionFailure() << "final pose differs";
  if (std::memcmp(a.duty_factor.data(), b.duty_factor.data(), sizeof a.duty_factor) != 0 ||
      std::memcmp(a.body_orientation.data(), b.body_orientation.data(),
                  sizeof a.body_orientation) != 0 ||
      !same_bits(a.mean_contacts, b.mean_contacts) || !same_bits(a.airborne, b.airborne) ||
      !same_bits(a.max_joint_speed, b.max_joint_speed) ||
      !same_bits(a.max_joint_torque, b.max_joint_torque))
    return ::testing::AssertionFailure() << "summaries differ";
  return ::testing::AssertionSuccess();
}

}  // namespace ruda::testing
