#include "engine/orientation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ruda {
namespace {

// the rotation matrix's columns of a unit quaternion (w, x, y, z): the frame's x, y, z axes
struct Axes {
  double f[3], l[3], u[3];
};
Axes axes_of(const double q[4]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {{1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)},
          {2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)},
          {2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)}};
}

// acos of a dot product that rounding may push just past +-1
double safe_acos(double c) { return std::acos(std::clamp(c, -1.0, 1.0)); }

}  // namespace

TorsoAngles torso_angles(const double q[4]) {
  const Axes a = axes_of(q);
  TorsoAngles t;
  t.up_z = a.u[2];
  t.pitch = safe_acos(a.f[2]);
  if (!(a.u[2] > 0)) t.pitch = -t.pitch;
  // u_r: the forward axis's horizontal projection, normalised (zero when f is vertical)
  const double h = std::hypot(a.f[0], a.f[1]);
  const double rx = h > 0 ? a.f[0] / h : 0, ry = h > 0 ? a.f[1] / h : 0;
  // u_theta = z x u_r = (-ry, rx, 0)
  t.roll = safe_acos(-ry * a.l[0] + rx * a.l[1]);
  if (!(-ry * a.u[0] + rx * a.u[1] < 0)) t.roll = -t.roll;
  t.yaw = safe_acos(rx);
  if (!(ry > 0)) t.yaw = -t.yaw;
  return t;
}

std::array<double, 3> quat_to_euler_xyz(const double q[4]) {
  const Axes a = axes_of(q);
  // R(i, j) is component i of axis j; with R = Rx(a) Ry(b) Rz(c):
  // R02 = sin b, R12 = -sin a cos b, R22 = cos a cos b, R01 = -cos b sin c, R00 = cos b cos c
  const double r02 = a.u[0], r12 = a.u[1], r22 = a.u[2], r01 = a.l[0], r00 = a.f[0];
  return {std::atan2(-r12, r22), std::asin(std::clamp(r02, -1.0, 1.0)), std::atan2(-r01, r00)};
}

std::array<double, 3> quat_to_roll_pitch_yaw(const double q[4]) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  double roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  // clamp: rounding can push the sine just past 1 at pitch = +-pi/2
  double pitch = std::asin(std::clamp(2 * (w * y - z * x), -1.0, 1.0));
  double yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return {roll, pitch, yaw};
}

std::array<double, 4> quat_relative(const double a[4], const double b[4]) {
  // conj(a) = (aw, -ax, -ay, -az); Hamilton product conj(a) * b
  const double aw = a[0], ax = -a[1], ay = -a[2], az = -a[3];
  const double bw = b[0], bx = b[1], by = b[2], bz = b[3];
  return {aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
          aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw};
}

double wrap_angle(double angle) {
  constexpr double kPi = std::numbers::pi;
  double wrapped = std::remainder(angle, 2 * kPi);  // in [-pi, pi]
  return wrapped;
}

}  // namespace ruda
