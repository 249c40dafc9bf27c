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
// No velocity-limit constraint holds a joint: the lab's DART 6.9 clips the servo's command to the
// velocity limit but enforces only position limits (velocity-limit constraints came with DART
// 6.10), so a load beyond the effort limit can back-drive a joint past its velocity limit; the
// DART backend makes 6.12 do the same (engine/dart/dart_model.cc).
//
// Everything else is MuJoCo's own step: mj_step's stages, MuJoCo's Euler integrator (joint
// damping implicit), its contacts, solver and options. MuJoCo's actuator law is not applied
// (the actuators declare the command and the limits). Sensors are not computed. The solver
// starts where the servos' commands would take their joints (ServoParameters::warm_start):
// the same problem, solved to the same optimum in about half MuJoCo's Newton iterations.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

#include "engine/servo.h"

namespace ruda {

// what one mjData's servo steps keep; one per thread, like the mjData
struct ServoWorkspace {
  std::vector<int> row;         // (kServos) each servo's friction row in the current step
  std::vector<int> row_of_dof;  // (nv) scratch for finding them
  long backdriven_steps = 0;    // steps ending with a joint past its velocity limit
  long steps = 0;               // steps made
  long solver_iterations = 0;   // the constraint solver's iterations over them
};

// how far past its velocity limit (a fraction of it) a joint may end a step before the step
// counts as back-driven: the servo's soft row reaches 99.9 % of its command, not all of it
inline constexpr double kVelocityLimitSlack = 0.01;

// what decides the servo step's cost and rounding, as summary.json records it: the warm start
// (servo.h) and the model's solver options
struct ServoSolverSettings {
  bool warm_start = true;
  const char* solver = "";  // Newton, CG or PGS
  int iterations = 0;       // the solver's most per step
  double tolerance = 0;
  const char* jacobian = "";   // dense, sparse or auto
  const char* collision = "";  // all, predefined or dynamic (contact_pairs.h)
  const char* cone = "";       // pyramidal or elliptic
};
ServoSolverSettings servo_solver_settings(const mjModel* m, const ServoParameters& servo);

// one step of d with ctrl holding the servos' velocity commands; afterwards d->actuator_force
// holds the force each servo exerted during the step (N·m, within its effort limits). raises
// MuJoCo's warnings as mj_step does (bad state: reset, warning counted)
void servo_step(const mjModel* m, mjData* d, const ServoParameters& servo, ServoWorkspace& w);

}  // namespace ruda
