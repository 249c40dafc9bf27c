// When a leg touches the ground: one geometric rule, the same on every engine.
//
// The lab's duty factor (hexapod_dart descriptors.hpp, DutyCycle) counts a leg as on the ground
// when its tibia link collides, the tibia box or the foot sphere. Engines disagree on what a
// contact is (MuJoCo's soft contacts rest a loaded foot a little below the floor; DART's
// penetration correction rests it at the surface; Bullet reports points still separated), so
// ruda decides from the geometry alone: a leg touches when the lowest point of any collision
// geom of its tibia body is at most kTouchTolerance above the floor plane. Both engines apply it
// to the state in which the step's contacts are solved (the step's start).
#pragma once

namespace ruda {

// how far above the floor a geom's lowest point may be and still count as touching (m): chosen
// by measurement (models/README.md "Contacts"): above the depth at which both engines rest a
// loaded foot, below a foot's clearance in a step's swing
inline constexpr double kTouchTolerance = 0.002;

// the height of a geom's lowest point above the plane z = floor_z. type is a MuJoCo geom type
// (box, sphere, capsule, cylinder or ellipsoid), size MuJoCo's geom size (half
// sizes), pos the geom's centre in the world, mat its world rotation (3 x 3, row-major)
double lowest_point_height(int type, const double size[3], const double pos[3], const double mat[9],
                           double floor_z);

// true when the geom counts as touching the floor
inline bool touches_floor(int type, const double size[3], const double pos[3], const double mat[9],
                          double floor_z) {
  return lowest_point_height(type, size, pos, mat, floor_z) <= kTouchTolerance;
}

}  // namespace ruda
