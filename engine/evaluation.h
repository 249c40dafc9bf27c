// The engine's vocabulary: what goes into an evaluation (a genome) and what comes out.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/util/genome.h"

namespace ruda {

inline constexpr int kLegs = 6;
inline constexpr int kControlledJoints = 12;  // hip alpha and knee beta of each leg
inline constexpr int kStreams = 18;           // 12 joint angles, torso x y z, roll pitch yaw
inline constexpr int kSamples = 30;           // 10 Hz over a 3 s episode

// a torso's position and orientation. In the world frame (final_pose, the streams) roll, pitch
// and yaw are the paper's angles (torso_angles in orientation.h: pitch +pi/2 upright, -pi/2 on
// its back); in the start's frame (final_pose_initial) they are the X-Y-Z Euler angles of the
// rotation since the start (quat_to_euler_xyz; yaw is the lab's arrival angle). up_z: the z
// component of the torso's up axis in that frame (+1 upright, -1 on its back)
struct Pose {
  double x = 0, y = 0, z = 0;
  double roll = 0, pitch = 0, yaw = 0;
  double up_z = 0;
};

// why an evaluation has no usable result; kValid when it has one
enum class Status : std::uint8_t {
  kValid = 0,
  kBadGenome,         // wrong length, NaN or infinite value
  kNumericalFailure,  // NaN state or MuJoCo's bad-acceleration reset
  kFlyingOff,         // torso left the plausible region (speed or height)
  kCapacityExceeded,  // contacts or constraints beyond the model's <size>
  kSimulatorError,    // MuJoCo raised an error during the episode
};

// a short lowercase name of a status, as written in JSON and summaries
const char* status_name(Status status);

// everything one episode records; every downstream descriptor and fitness is computed from it
struct EvaluationResult {
  std::int64_t index = -1;  // position of the genome in its batch
  Status status = Status::kValid;
  std::string reason;  // human-readable detail when status != kValid

  // sensory streams for the encoder, stream-major: streams[s * kSamples + t]  (18 x 30)
  // rows 0..11 joint angles (alpha_0, beta_0, ..., alpha_5, beta_5), 12..14 torso x y z,
  // 15..17 torso roll pitch yaw (the paper's angles, as final_pose); sample t is taken at time
  // (t + 1) / 10 s. The joint angles are the controller's alpha and beta (episode.h)
  std::array<double, kStreams * kSamples> streams{};

  Pose final_pose;          // torso pose in the world frame at the end of the episode
  Pose final_pose_initial;  // the same, in the torso's frame at the episode's start (x, y, yaw)

  // per leg, the fraction of simulation steps in which its tibia touches the floor (contact_rule.h)
  std::array<double, kLegs> duty_factor{};

  // fractions of steps with roll, pitch, yaw (Z-Y-X Euler angles of the rotation since the start:
  // Cully et al. 2015's body orientation) above +theta and below -theta:
  // (roll+, roll-, pitch+, pitch-, yaw+, yaw-), theta = 0.005 pi
  std::array<double, 6> body_orientation{};

  // the servos' extremes over joints and physics steps: largest |qdot| of the 18 joints (rad/s)
  // and largest |force| of their actuators (N·m)
  double max_joint_speed = 0;
  double max_joint_torque = 0;

  std::int64_t steps = 0;    // physics steps made
  double mean_contacts = 0;  // contacts per step, averaged over the episode
  double airborne = 0;       // fraction of steps in which no tibia touches the floor

  bool valid() const { return status == Status::kValid; }
};

}  // namespace ruda
