// Rotations as the engine reports them: the paper's torso angles, X-Y-Z Euler angles of a
// rotation between two frames, and Z-Y-X Euler angles (the body-orientation descriptor).
#pragma once

#include <array>

namespace ruda {

// the paper's pitch, roll and yaw of the torso, as the lab's AURORA code computes its ground
// truth (cpp/environments/hexapod/fit_hexapod_abstract.hpp, update_ground_truth). With f, l, u
// the torso's forward, left and up axes in the world, z = (0, 0, 1), u_r the normalised
// horizontal projection of f and u_theta = z x u_r:
//   pitch = +-acos(f . z),       + when u . z > 0
//   roll  = +-acos(u_theta . l), + when u_theta . u < 0
//   yaw   = +-acos(u_r . x),     + when u_r . y > 0
// so a level, upright torso has pitch +pi/2, one lying level on its back -pi/2 (the paper's
// half-roll target), nose straight up 0. These are not Euler angles. Where f is vertical, u_r is
// the zero vector (as Eigen's normalized() leaves it in the lab's code): roll -pi/2, yaw -pi/2.
// up_z is u . z: +1 upright, -1 on its back.
struct TorsoAngles {
  double pitch = 0, roll = 0, yaw = 0;
  double up_z = 0;
};
TorsoAngles torso_angles(const double q[4]);

// X-Y-Z Euler angles (a, b, c) of a unit quaternion, R = Rx(a) Ry(b) Rz(c), as DART's
// matrixToEulerXYZ returns them: the lab's navigation takes c of R_start^-1 R_end as the arrival
// angle (AURORA's orientation_error)
std::array<double, 3> quat_to_euler_xyz(const double q[4]);

// roll, pitch, yaw of a unit quaternion (w, x, y, z) in the Z-Y-X convention (yaw about z, then
// pitch about y, then roll about x)
std::array<double, 3> quat_to_roll_pitch_yaw(const double q[4]);

// the rotation taking frame a to frame b, b expressed in a: conj(a) * b, both (w, x, y, z)
std::array<double, 4> quat_relative(const double a[4], const double b[4]);

// an angle wrapped to [-pi, pi]
double wrap_angle(double angle);

}  // namespace ruda
