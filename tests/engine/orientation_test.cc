#include "engine/orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ruda {
namespace {

constexpr double kPi = std::numbers::pi;

// quaternion of yaw about z, then pitch about y, then roll about x
std::array<double, 4> from_rpy(double roll, double pitch, double yaw) {
  double cr = std::cos(roll / 2), sr = std::sin(roll / 2);
  double cp = std::cos(pitch / 2), sp = std::sin(pitch / 2);
  double cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

TEST(OrientationTest, RecoversRollPitchYaw) {
  for (auto [r, p, y] : {std::array{0.1, -0.4, 2.0}, {-1.2, 0.3, -2.9}, {0.0, -1.5, 0.5}}) {
    auto q = from_rpy(r, p, y);
    auto rpy = quat_to_roll_pitch_yaw(q.data());
    EXPECT_NEAR(rpy[0], r, 1e-12);
    EXPECT_NEAR(rpy[1], p, 1e-12);
    EXPECT_NEAR(rpy[2], y, 1e-12);
  }
}

TEST(OrientationTest, RelativeRotationOfTwoYawsIsTheirDifference) {
  auto a = from_rpy(0, 0, 0.7), b = from_rpy(0, 0, -0.2);
  auto rel = quat_relative(a.data(), b.data());
  EXPECT_NEAR(quat_to_roll_pitch_yaw(rel.data())[2], -0.9, 1e-12);
}

TEST(OrientationTest, WrapsAnglesToPlusMinusPi) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.3), 0.3, 1e-15);
  EXPECT_LE(std::abs(wrap_angle(7 * kPi)), kPi);
}

}  // namespace
}  // namespace ruda
