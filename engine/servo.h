// The joints' servo, as the lab's DART simulations drive them (hexapod_dart, robot_dart).
//
// At every physics step (not only at the 50 Hz control ticks) each joint gets the velocity
// command
//   v = clip(step_fraction * (q_target - q) / dt, velocity_lo, velocity_hi)
// which a force-bounded velocity actuator tracks (force within [force_lo, force_hi]). The lab uses
// step_fraction = 1/pi, so a step corrects 1/pi of the error; for any error above
// v_max * pi * dt the joint moves at full speed. Nothing of this is a C++ constant: the model
// says it, so another robot file can change it.
//   - velocity limits: each actuator's ctrlrange,
//   - effort limits: each actuator's forcerange (symmetric),
//   - step_fraction: <custom><numeric name="servo_step_fraction" data="..."/></custom>,
//   - warm start: <numeric name="servo_warm_start" data="0"/> starts MuJoCo's solver where
//     MuJoCo would (the last step's accelerations) instead of at the servos' commands
//     (servo_step.h); 1, the default, is what every run uses. 0 is there to measure the choice.
// Every actuator must be a velocity actuator (<velocity kv=...>: gain kv, bias -kv qdot) on a
// hinge with frictionloss > 0. MuJoCo realises the servo with the joint's friction row
// (servo_step.h), DART with its own Joint::SERVO; neither applies the actuator's kv, which is
// there for programs that step the file with plain mj_step.
#pragma once

#include <mujoco/mujoco.h>

#include <array>

#include "engine/hexapod.h"

namespace ruda {

inline constexpr int kServos = 3 * kLegs;  // hip, knee, ankle of each leg
inline constexpr const char* kServoStepFractionName = "servo_step_fraction";
inline constexpr const char* kServoWarmStartName = "servo_warm_start";

// what the servo needs, per servo slot s = 3 * leg + {0 hip, 1 knee, 2 ankle}; immutable, shared
struct ServoParameters {
  double step_fraction = 0;  // of the position error each physics step's command corrects
  bool warm_start = true;    // MuJoCo's solver starts at the servos' commands (servo_step.h)
  std::array<int, kServos> actuator{}, qpos{}, qvel{};
  std::array<double, kServos> velocity_lo{}, velocity_hi{};  // rad/s
  std::array<double, kServos> force_lo{}, force_hi{};        // N·m
};

// reads the servo from m for the hexapod's 18 actuators; throws MujocoError naming the
// actuator or the missing numeric when m does not describe this servo
ServoParameters find_servo(const mjModel* m, const HexapodLayout& h);

// true when actuator a of m is a velocity actuator: fixed gain kv > 0, affine bias (0, 0, -kv),
// no activation dynamics, gear 1 on a joint. DART's backend turns these into Joint::SERVO
bool is_velocity_actuator(const mjModel* m, int a);

// the velocity commands for the current state, written into ctrl (nu): targets (kServos) in
// slot order, qpos in MuJoCo's layout, dt the physics timestep
void servo_commands(const ServoParameters& servo, const double* targets, const double* qpos,
                    double dt, double* ctrl);

}  // namespace ruda
