#include "engine/orientation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ruda {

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
