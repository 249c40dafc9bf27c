#include "engine/hexapod.h"

#include <algorithm>
#include <string>

#include "engine/contact_pairs.h"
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

// the joint signs from the model's custom numeric, or the lab's when it has none
std::array<double, 3> joint_signs(const mjModel* m) {
  std::array<double, 3> sign{-1, 1, 1};
  const int id = mj_name2id(m, mjOBJ_NUMERIC, kLegJointSignsName);
  if (id < 0) return sign;
  if (m->numeric_size[id] != 3) {
    throw MujocoError(std::string("numeric '") + kLegJointSignsName +
                      "' must hold three values (hip, knee, ankle), each 1 or -1");
  }
  for (int k = 0; k < 3; ++k) {
    const double v = m->numeric_data[m->numeric_adr[id] + k];
    if (v != 1 && v != -1) {
      throw MujocoError(std::string("numeric '") + kLegJointSignsName + "' value " +
                        std::to_string(v) + " is not 1 or -1");
    }
    sign[k] = v;
  }
  return sign;
}

}  // namespace

HexapodLayout find_hexapod_layout(const mjModel* m) {
  HexapodLayout h;
  h.torso_body = require_id(m, mjOBJ_BODY, "torso", "body");
  h.floor_geom = require_id(m, mjOBJ_GEOM, "floor", "geom");
  // the contact rule measures heights above the floor (contact_rule.h): a level plane
  const double* fq = m->geom_quat + 4 * h.floor_geom;
  const double normal_z = 1 - 2 * (fq[1] * fq[1] + fq[2] * fq[2]);
  if (m->geom_type[h.floor_geom] != mjGEOM_PLANE || m->geom_bodyid[h.floor_geom] != 0 ||
      normal_z < 1 - 1e-9) {
    throw MujocoError("geom 'floor' must be a level plane on the world body");
  }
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
    const int tibia = require_id(m, mjOBJ_BODY, "tibia_" + s, "body");
    if (m->geom_bodyid[h.foot_geom[l]] != tibia) {
      throw MujocoError("geom 'foot_" + s + "' is not on body 'tibia_" + s + "'");
    }
    // the tibia's geoms that can touch the floor, of the shapes the contact rule measures
    for (int g = m->body_geomadr[tibia]; g < m->body_geomadr[tibia] + m->body_geomnum[tibia]; ++g) {
      const int f = h.floor_geom;
      if (!(m->geom_contype[g] & m->geom_conaffinity[f]) &&
          !(m->geom_contype[f] & m->geom_conaffinity[g]))
        continue;
      const int type = m->geom_type[g];
      if (type != mjGEOM_BOX && type != mjGEOM_SPHERE && type != mjGEOM_CAPSULE &&
          type != mjGEOM_CYLINDER && type != mjGEOM_ELLIPSOID) {
        throw MujocoError("tibia_" + s + "'s colliding geom " + std::to_string(g) +
                          " is a mesh, height field or plane: the contact rule measures boxes, "
                          "spheres, capsules, cylinders and ellipsoids");
      }
      h.tibia_geoms[l].push_back(g);
    }
    if (!m->jnt_limited[hip] || !m->jnt_limited[knee]) {
      throw MujocoError("joints 'hip_" + s + "' and 'knee_" + s + "' must have a range");
    }
  }
  h.joint_sign = joint_signs(m);
  check_pairs_restate_geoms(m);  // the contacts the tibias' geoms were read from are MuJoCo's
  for (int l = 0; l < kLegs; ++l) {
    const int hip = m->dof_jntid[h.hip_qvel[l]], knee = m->dof_jntid[h.knee_qvel[l]];
    // an angle's range is its joint's range seen through the joint's sign
    const double sh = h.joint_sign[0], sk = h.joint_sign[1];
    h.hip_range_lo[l] = std::min(sh * m->jnt_range[2 * hip], sh * m->jnt_range[2 * hip + 1]);
    h.hip_range_hi[l] = std::max(sh * m->jnt_range[2 * hip], sh * m->jnt_range[2 * hip + 1]);
    h.knee_range_lo[l] = std::min(sk * m->jnt_range[2 * knee], sk * m->jnt_range[2 * knee + 1]);
    h.knee_range_hi[l] = std::max(sk * m->jnt_range[2 * knee], sk * m->jnt_range[2 * knee + 1]);
  }
  return h;
}

}  // namespace ruda
