#include "engine/servo.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/mujoco_model.h"

namespace ruda {
namespace {

std::string actuator_name(const mjModel* m, int a) {
  const char* n = mj_id2name(m, mjOBJ_ACTUATOR, a);
  return n && *n ? n : "actuator " + std::to_string(a);
}

// the servo's step fraction from the model's custom numeric
double read_step_fraction(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, kServoStepFractionName);
  if (id < 0) {
    throw MujocoError(std::string("model has no <custom><numeric name=\"") +
                      kServoStepFractionName +
                      "\"> (the fraction of the position error each physics step's velocity "
                      "command corrects; the lab's servo uses 1/pi)");
  }
  if (m->numeric_size[id] != 1) {
    throw MujocoError(std::string("numeric '") + kServoStepFractionName +
                      "' must hold exactly one value");
  }
  const double f = m->numeric_data[m->numeric_adr[id]];
  if (!(f > 0 && f <= 1)) {
    throw MujocoError(std::string("numeric '") + kServoStepFractionName + "' is " +
                      std::to_string(f) + ", outside (0, 1]");
  }
  return f;
}

// whether the solver starts at the servos' commands: the optional numeric, 1 when absent
bool read_warm_start(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_NUMERIC, kServoWarmStartName);
  if (id < 0) return true;
  const double v = m->numeric_size[id] == 1 ? m->numeric_data[m->numeric_adr[id]] : -1;
  if (v != 0 && v != 1) {
    throw MujocoError(std::string("numeric '") + kServoWarmStartName +
                      "' must hold one value, 0 or 1");
  }
  return v == 1;
}

}  // namespace

bool is_velocity_actuator(const mjModel* m, int a) {
  const double* gain = m->actuator_gainprm + mjNGAIN * a;
  const double* bias = m->actuator_biasprm + mjNBIAS * a;
  return m->actuator_trntype[a] == mjTRN_JOINT && m->actuator_dyntype[a] == mjDYN_NONE &&
         m->actuator_gaintype[a] == mjGAIN_FIXED && m->actuator_biastype[a] == mjBIAS_AFFINE &&
         gain[0] > 0 && bias[0] == 0 && bias[1] == 0 && bias[2] == -gain[0] &&
         m->actuator_gear[6 * a] == 1;
}

ServoParameters find_servo(const mjModel* m, const HexapodLayout& h) {
  if (m->opt.disableflags & (mjDSBL_CONSTRAINT | mjDSBL_FRICTIONLOSS)) {
    throw MujocoError(
        "the servo needs constraints and friction loss enabled (<flag "
        "constraint=\"enable\" frictionloss=\"enable\">)");
  }
  ServoParameters s;
  s.step_fraction = read_step_fraction(m);
  s.warm_start = read_warm_start(m);
  for (int l = 0; l < kLegs; ++l) {
    const int actuators[3] = {h.hip_actuator[l], h.knee_actuator[l], h.ankle_actuator[l]};
    const int qpos[3] = {h.hip_qpos[l], h.knee_qpos[l], h.ankle_qpos[l]};
    const int qvel[3] = {h.hip_qvel[l], h.knee_qvel[l], h.ankle_qvel[l]};
    for (int k = 0; k < 3; ++k) {
      const int slot = 3 * l + k, a = actuators[k];
      const std::string name = "actuator '" + actuator_name(m, a) + "'";
      if (!is_velocity_actuator(m, a)) {
        throw MujocoError(name + " is not a velocity servo (<velocity kv=\"...\"> on its joint)");
      }
      if (!m->actuator_ctrllimited[a] || !(m->actuator_ctrlrange[2 * a] < 0) ||
          !(m->actuator_ctrlrange[2 * a + 1] > 0)) {
        throw MujocoError(name + " needs a ctrlrange around 0: the joint's velocity limits");
      }
      if (!m->actuator_forcelimited[a] || !(m->actuator_forcerange[2 * a + 1] > 0) ||
          m->actuator_forcerange[2 * a] != -m->actuator_forcerange[2 * a + 1]) {
        throw MujocoError(name + " needs a symmetric forcerange (-E E): the joint's effort limit");
      }
      // the servo is carried by the joint's friction-loss row (servo_step.h)
      if (!(m->dof_frictionloss[qvel[k]] > 0)) {
        throw MujocoError("joint of " + name +
                          " needs frictionloss > 0: its friction row carries the servo "
                          "(engine/servo_step.h; the engine sets the row's bound to the effort)");
      }
      s.actuator[slot] = a;
      s.qpos[slot] = qpos[k];
      s.qvel[slot] = qvel[k];
      s.velocity_lo[slot] = m->actuator_ctrlrange[2 * a];
      s.velocity_hi[slot] = m->actuator_ctrlrange[2 * a + 1];
      s.force_lo[slot] = m->actuator_forcerange[2 * a];
      s.force_hi[slot] = m->actuator_forcerange[2 * a + 1];
    }
  }
  return s;
}

void servo_commands(const ServoParameters& s, const double* targets, const double* qpos, double dt,
                    double* ctrl) {
  const double gain = s.step_fraction / dt;
  for (int k = 0; k < kServos; ++k) {
    const double v = gain * (targets[k] - qpos[s.qpos[k]]);
    ctrl[s.actuator[k]] = std::clamp(v, s.velocity_lo[k], s.velocity_hi[k]);
  }
}

}  // namespace ruda
