// Rotations as the engine reports them: Z-Y-X Euler angles (yaw, pitch, roll).
#pragma once

#include <array>

namespace ruda {

// roll, pitch, yaw of a unit quaternion (w, x, y, z) in the Z-Y-X convention
std::array<double, 3> quat_to_roll_pitch_yaw(const double q[4]);

// the rotation taking frame a to frame b, b expressed in a: conj(a) * b, both (w, x, y, z)
std::array<double, 4> quat_relative(const double a[4], const double b[4]);

// an angle wrapped to [-pi, pi]
double wrap_angle(double angle);

}  // namespace ruda
