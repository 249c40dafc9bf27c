// Where the hexapod's parts live in a compiled mjModel, found once by name.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <vector>

#include "engine/evaluation.h"

namespace ruda {

// indices into an mjModel's arrays; immutable after construction, shared by all threads
struct HexapodLayout {
  int torso_body = -1;
  int floor_geom = -1;
  int root_qpos = -1;  // free joint: x y z qw qx qy qz
  int root_qvel = -1;  // free joint: vx vy vz wx wy wz

  // per leg l: hip (alpha), knee (beta), ankle (beta's follower: see joint_sign)
  std::array<int, kLegs> hip_qpos{}, knee_qpos{}, ankle_qpos{};
  std::array<int, kLegs> hip_qvel{}, knee_qvel{}, ankle_qvel{};
  std::array<int, kLegs> hip_actuator{}, knee_actuator{}, ankle_actuator{};
  std::array<int, kLegs> foot_geom{};
  // per leg, the collision geoms of its tibia body (the ones that count as the leg's contact)
  std::array<std::vector<int>, kLegs> tibia_geoms;

  // the controller's angles alpha, beta, beta become the hip, knee and ankle joints' targets
  // times these signs (and a joint's position times its sign is the angle the controller reads).
  // The lab's convention (hexapod_dart HexapodControl, AURORA HexaPolicy: target_i =
  // ((i % 3 == 1) ? +1 : -1) angle_i on the angles (alpha, beta, -beta)) is (-1, +1, +1): the
  // ankle's joint target equals the knee's, so the tibia keeps its orientation to the coxa.
  // From <custom><numeric name="leg_joint_signs" data="hip knee ankle"/>, each +-1; the lab's
  // when the model has none
  std::array<double, 3> joint_sign{-1, 1, 1};

  // the ranges of the controller's angles alpha and beta (the hip's and knee's joint limits seen
  // through their signs), used to scale the controller's inputs and outputs
  std::array<double, kLegs> hip_range_lo{}, hip_range_hi{}, knee_range_lo{}, knee_range_hi{};
};

inline constexpr const char* kLegJointSignsName = "leg_joint_signs";

// the revision of what the engine makes of the robot beyond its model file: 2 since the lab's
// leg convention, the paper's torso angles and the tibia contact rule (CHANGELOG.md). A run
// records it, and a run of another revision is not resumed
inline constexpr int kRobotRevision = 2;

// finds torso, floor, root, hip_l/knee_l/ankle_l joints and actuators, foot_l geoms and tibia_l
// bodies (l = 0..5) and the joint signs; throws MujocoError naming the first missing or mistyped
// element
HexapodLayout find_hexapod_layout(const mjModel* m);

}  // namespace ruda
