// One MuJoCo physics step with the joints' servo realised as DART's Joint::SERVO is: a velocity
// constraint whose force is bounded by the effort limit, solved together with the contacts and
// joint limits (see servo.h for the command law).
//
// MuJoCo 2.2.2 has no such actuator. Its velocity actuator, stiff enough to track in one step,
// needs implicit integration, and 2.2.2's implicit integrator keeps the actuator's derivative
// when the force is clamped (a saturated joint then accelerates E / (dt kv) instead of E / M;
// on this robot with kv 20 joints realised 13 N·m against a 4 N·m limit) and solves contacts
// with the explicit mass matrix. But MuJoCo has the constraint itself: a joint's friction loss
// is a velocity row with its force bounded by the friction loss, solved by MuJoCo's constraint
// solver with every other row. This step uses that row as the servo: it sets the row's
// reference acceleration to reach the command within the step, (v_cmd - v) / dt, and its bound
// to the effort limit. So the servo's force never leaves ±effort, and the contacts see it.
//
// DART also enforces each joint's velocity limits (with its position limits, the lab's
// setLimitEnforcement): a load beyond the effort cannot back-drive a joint faster than its
// limit. Here, a joint that would end the step beyond its velocity limit has its row aimed at
// the limit with an unbounded force, and the constraints are solved again; the servo's share
// of that row's force is reported as its effort.
//
// Everything else is MuJoCo's own step: mj_step's stages, MuJoCo's Euler integrator (joint
// damping implicit), its contacts, solver and options. MuJoCo's actuator law is not applied
// (the actuators declare the command and the limits). Sensors are not computed.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "engine/servo.h"

namespace ruda {

// what one mjData's servo steps keep; one per thread, like the mjData
struct ServoWorkspace {
  std::vector<mjtNum> warmstart;  // (nv) the solver's warm start at the step's start
  std::vector<int> row;           // (kServos) each servo's friction row in the current step
  std::vector<int> row_of_dof;    // (nv) scratch for finding them
  long held_steps = 0;            // steps in which a velocity limit held a joint
};

// a bound that no force of this robot reaches: a velocity-limited row's "unbounded" force
inline constexpr double kHeldForceBound = 1e10;  // N·m
// how far past its velocity limit (a fraction of it) a joint may end a step before the limit
// holds it: the servo's soft row reaches 99.9 % of its command, not all of it
inline constexpr double kVelocityLimitSlack = 0.01;
// a held row's regulariser relative to the servo's: near hard, so the contacts pressing the
// joint cannot push it past its limit
inline constexpr double kHeldRowSoftness = 0.01;

// one step of d with ctrl holding the servos' velocity commands; afterwards d->actuator_force
// holds the force each servo exerted during the step (N·m, within its effort limits). raises
// MuJoCo's warnings as mj_step does (bad state: reset, warning counted)
void servo_step(const mjModel* m, mjData* d, const ServoParameters& servo, ServoWorkspace& w);

}  // namespace ruda
