// Where the hexapod's parts live in a compiled mjModel, found once by name.
#pragma once

#include <mujoco/mujoco.h>

#include <array>

#include "engine/evaluation.h"

namespace ruda {

// indices into an mjModel's arrays; immutable after construction, shared by all threads
struct HexapodLayout {
  int torso_body = -1;
  int floor_geom = -1;
  int root_qpos = -1;  // free joint: x y z qw qx qy qz
  int root_qvel = -1;  // free joint: vx vy vz wx wy wz

  // per leg l: hip (alpha), knee (beta), ankle (driven to -beta)
  std::array<int, kLegs> hip_qpos{}, knee_qpos{}, ankle_qpos{};
  std::array<int, kLegs> hip_qvel{}, knee_qvel{}, ankle_qvel{};
  std::array<int, kLegs> hip_actuator{}, knee_actuator{}, ankle_actuator{};
  std::array<int, kLegs> foot_geom{};

  // the joints' lower and upper limits, used to scale the controller's outputs
  std::array<double, kLegs> hip_range_lo{}, hip_range_hi{}, knee_range_lo{}, knee_range_hi{};
};

// finds torso, floor, root, hip_l/knee_l/ankle_l joints and actuators and foot_l geoms
// (l = 0..5); throws MujocoError naming the first missing or mistyped element
HexapodLayout find_hexapod_layout(const mjModel* m);

}  // namespace ruda
