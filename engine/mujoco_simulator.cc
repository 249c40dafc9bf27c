#include "engine/mujoco_simulator.h"

#include "engine/contact_rule.h"

namespace ruda {

// the tibias' geoms where the step solved its contacts (servo_step's mj_fwdPosition)
int MujocoSimulator::contacts(std::array<bool, kLegs>& touching) const {
  const HexapodLayout& h = plan_.layout;
  const double floor_z = d_->geom_xpos[3 * h.floor_geom + 2];
  for (int l = 0; l < kLegs; ++l) {
    touching[l] = false;
    for (int g : h.tibia_geoms[l]) {
      touching[l] =
          touching[l] || touches_floor(m_->geom_type[g], m_->geom_size + 3 * g,
                                       d_->geom_xpos + 3 * g, d_->geom_xmat + 9 * g, floor_z);
    }
  }
  return d_->ncon;
}

// the numerical trouble MuJoCo counted in d during the last step, as a status
Status MujocoSimulator::trouble(std::string* reason) const {
  const mjData* d = d_;
  if (d->warning[mjWARN_BADQACC].number || d->warning[mjWARN_BADQVEL].number ||
      d->warning[mjWARN_BADQPOS].number) {
    *reason = "simulation went unstable (MuJoCo reset the state on a bad qpos, qvel or qacc)";
    return Status::kNumericalFailure;
  }
  if (d->warning[mjWARN_CONTACTFULL].number || d->warning[mjWARN_CNSTRFULL].number) {
    *reason = "contacts or constraints exceeded the model's capacity (<size nconmax njmax>)";
    return Status::kCapacityExceeded;
  }
  return Status::kValid;
}

}  // namespace ruda
