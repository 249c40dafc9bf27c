#include "engine/hexapod.h"

#include <string>

#include "engine/mujoco_model.h"

namespace ruda {
namespace {

int require_id(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw MujocoError(std::string("model has no ") + what + " named '" + name + "'");
  return id;
}

int require_joint(const mjModel* m, const std::string& name, int type) {
  int id = require_id(m, mjOBJ_JOINT, name, "joint");
  if (m->jnt_type[id] != type) {
    throw MujocoError("joint '" + name + "' has the wrong type (expected " +
                      (type == mjJNT_FREE ? "free" : "hinge") + ")");
  }
  return id;
}

// the actuator must drive the named joint directly
int require_actuator(const mjModel* m, const std::string& name, int joint) {
  int id = require_id(m, mjOBJ_ACTUATOR, name, "actuator");
  if (m->actuator_trntype[id] != mjTRN_JOINT || m->actuator_trnid[2 * id] != joint) {
    throw MujocoError("actuator '" + name + "' does not drive joint '" + name + "'");
  }
  return id;
}

}  // namespace

HexapodLayout find_hexapod_layout(const mjModel* m) {
  HexapodLayout h;
  h.torso_body = require_id(m, mjOBJ_BODY, "torso", "body");
  h.floor_geom = require_id(m, mjOBJ_GEOM, "floor", "geom");
  int root = require_joint(m, "root", mjJNT_FREE);
  if (m->jnt_bodyid[root] != h.torso_body) throw MujocoError("joint 'root' is not on body 'torso'");
  h.root_qpos = m->jnt_qposadr[root];
  h.root_qvel = m->jnt_dofadr[root];
  for (int l = 0; l < kLegs; ++l) {
    std::string s = std::to_string(l);
    int hip = require_joint(m, "hip_" + s, mjJNT_HINGE);
    int knee = require_joint(m, "knee_" + s, mjJNT_HINGE);
    int ankle = require_joint(m, "ankle_" + s, mjJNT_HINGE);
    h.hip_qpos[l] = m->jnt_qposadr[hip];
    h.knee_qpos[l] = m->jnt_qposadr[knee];
    h.ankle_qpos[l] = m->jnt_qposadr[ankle];
    h.hip_qvel[l] = m->jnt_dofadr[hip];
    h.knee_qvel[l] = m->jnt_dofadr[knee];
    h.ankle_qvel[l] = m->jnt_dofadr[ankle];
    h.hip_actuator[l] = require_actuator(m, "hip_" + s, hip);
    h.knee_actuator[l] = require_actuator(m, "knee_" + s, knee);
    h.ankle_actuator[l] = require_actuator(m, "ankle_" + s, ankle);
    h.foot_geom[l] = require_id(m, mjOBJ_GEOM, "foot_" + s, "geom");
    if (!m->jnt_limited[hip] || !m->jnt_limited[knee]) {
      throw MujocoError("joints 'hip_" + s + "' and 'knee_" + s + "' must have a range");
    }
    h.hip_range_lo[l] = m->jnt_range[2 * hip];
    h.hip_range_hi[l] = m->jnt_range[2 * hip + 1];
    h.knee_range_lo[l] = m->jnt_range[2 * knee];
    h.knee_range_hi[l] = m->jnt_range[2 * knee + 1];
  }
  return h;
}

}  // namespace ruda
