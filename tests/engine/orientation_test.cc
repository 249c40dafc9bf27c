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

// a rotation of angle a about a unit axis (x, y, z)
std::array<double, 4> about(double a, double x, double y, double z) {
  const double s = std::sin(a / 2);
  return {std::cos(a / 2), s * x, s * y, s * z};
}

// the Hamilton product p * q
std::array<double, 4> times(const std::array<double, 4>& p, const std::array<double, 4>& q) {
  return {p[0] * q[0] - p[1] * q[1] - p[2] * q[2] - p[3] * q[3],
          p[0] * q[1] + p[1] * q[0] + p[2] * q[3] - p[3] * q[2],
          p[0] * q[2] - p[1] * q[3] + p[2] * q[0] + p[3] * q[1],
          p[0] * q[3] + p[1] * q[2] - p[2] * q[1] + p[3] * q[0]};
}

TEST(OrientationTest, ThePapersPitchIsHalfPiUprightAndMinusHalfPiOnItsBack) {
  const auto upright = about(0, 0, 0, 1);
  TorsoAngles a = torso_angles(upright.data());
  EXPECT_NEAR(a.pitch, kPi / 2, 1e-12);
  EXPECT_NEAR(a.roll, 0, 1e-12);
  EXPECT_NEAR(a.yaw, 0, 1e-12);
  EXPECT_NEAR(a.up_z, 1, 1e-12);
  // rolled over onto its back (half a turn about the forward axis): the half-roll's target
  const auto back = about(kPi, 1, 0, 0);
  a = torso_angles(back.data());
  EXPECT_NEAR(a.pitch, -kPi / 2, 1e-12);
  EXPECT_NEAR(std::abs(a.roll), kPi, 1e-6);
  EXPECT_NEAR(a.up_z, -1, 1e-12);
  // flipped over its nose or tail onto its back (half a turn about the left axis): also -pi/2,
  // now facing backwards
  const auto flipped = about(kPi, 0, 1, 0);
  a = torso_angles(flipped.data());
  EXPECT_NEAR(a.pitch, -kPi / 2, 1e-12);
  EXPECT_NEAR(std::abs(a.yaw), kPi, 1e-6);
  // nose straight up (a quarter turn about the left axis, nose rising): 0, where Z-Y-X Euler
  // angles say -pi/2
  const auto nose_up = about(-kPi / 2, 0, 1, 0);
  EXPECT_NEAR(torso_angles(nose_up.data()).pitch, 0, 1e-7);
  EXPECT_NEAR(quat_to_roll_pitch_yaw(nose_up.data())[1], -kPi / 2, 1e-7);
  // nose tipped down by 0.3: 0.3 further from vertical
  const auto nose_down = about(0.3, 0, 1, 0);
  EXPECT_NEAR(torso_angles(nose_down.data()).pitch, kPi / 2 + 0.3, 1e-12);
}

TEST(OrientationTest, ThePapersRollAndYawTakeTheirSignsFromTheLeftAndUpAxes) {
  // a right-handed roll about the forward axis (left side up) is positive
  for (double r : {0.4, -0.4, 2.5, -2.5}) {
    const auto q = about(r, 1, 0, 0);
    EXPECT_NEAR(torso_angles(q.data()).roll, r, 1e-12) << r;
  }
  // the heading: positive towards +y, whatever the roll
  for (double y : {0.7, -0.7, 3.0, -3.0}) {
    const auto q = times(about(y, 0, 0, 1), about(0.3, 1, 0, 0));
    const TorsoAngles a = torso_angles(q.data());
    EXPECT_NEAR(a.yaw, y, 1e-12) << y;
    EXPECT_NEAR(a.roll, 0.3, 1e-12) << y;
    EXPECT_NEAR(a.pitch, kPi / 2, 1e-12) << y;
  }
}

TEST(OrientationTest, EulerXyzRecoversItsAngles) {
  // R = Rx(a) Ry(b) Rz(c), as DART's matrixToEulerXYZ reads it
  for (auto [a, b, c] : {std::array{0.1, -0.4, 2.0}, {-1.2, 0.3, -2.9}, {0.0, 0.0, 0.5}}) {
    const auto q = times(times(about(a, 1, 0, 0), about(b, 0, 1, 0)), about(c, 0, 0, 1));
    const auto xyz = quat_to_euler_xyz(q.data());
    EXPECT_NEAR(xyz[0], a, 1e-12);
    EXPECT_NEAR(xyz[1], b, 1e-12);
    EXPECT_NEAR(xyz[2], c, 1e-12);
  }
}

TEST(OrientationTest, WrapsAnglesToPlusMinusPi) {
  EXPECT_NEAR(wrap_angle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(0.3), 0.3, 1e-15);
  EXPECT_LE(std::abs(wrap_angle(7 * kPi)), kPi);
}

}  // namespace
}  // namespace ruda
