#include "engine/servo_step.h"

#include <algorithm>

#include "engine/mujoco_model.h"

namespace ruda {
namespace {

// the command a servo tracks: ctrl clipped to the velocity limits
double command(const mjData* d, const ServoParameters& s, int k) {
  return std::clamp(d->ctrl[s.actuator[k]], s.velocity_lo[k], s.velocity_hi[k]);
}

// each servo's friction row: mj_makeConstraint puts one per dof with friction loss, after the
// equality rows and before every other kind
void find_rows(const mjModel* m, const mjData* d, const ServoParameters& s, ServoWorkspace& w) {
  w.row_of_dof.assign(m->nv, -1);
  for (int r = 0; r < d->nefc; ++r) {
    if (d->efc_type[r] == mjCNSTR_FRICTION_DOF) {
      w.row_of_dof[d->efc_id[r]] = r;
    } else if (d->efc_type[r] != mjCNSTR_EQUALITY) {
      break;
    }
  }
  w.row.resize(kServos);
  for (int k = 0; k < kServos; ++k) w.row[k] = w.row_of_dof[s.qvel[k]];
}

}  // namespace

void servo_step(const mjModel* m, mjData* d, const ServoParameters& s, ServoWorkspace& w) {
  const mjtNum h = m->opt.timestep;
  const int nv = m->nv;
  mj_checkPos(m, d);
  mj_checkVel(m, d);
  mj_fwdPosition(m, d);
  mj_fwdVelocity(m, d);
  find_rows(m, d, s, w);
  for (int r : w.row) {
    if (r >= 0) continue;
    // rows left out when the constraint capacity is full (warned: the episode stops there)
    if (d->warning[mjWARN_CNSTRFULL].number) return;
    throw MujocoError("a servo's friction row is missing (a joint without frictionloss?)");
  }

  // the servos' rows: reach the command within the step, within the effort limits; MuJoCo's
  // own actuator law is not applied
  mju_zero(d->qfrc_actuator, nv);
  mju_zero(d->actuator_force, m->nu);
  for (int k = 0; k < kServos; ++k) {
    const int r = w.row[k];
    d->efc_aref[r] = (command(d, s, k) - d->qvel[s.qvel[k]]) / h;
    d->efc_frictionloss[r] = s.force_hi[k];
  }
  mj_fwdAcceleration(m, d);
  w.warmstart.assign(d->qacc_warmstart, d->qacc_warmstart + nv);
  mj_fwdConstraint(m, d);

  // velocity limits: a joint driven past one is held at it, and the rows solved again (a held
  // joint changes the others' loads: repeat until none is past, at most once per servo)
  bool held_any = false;
  for (int round = 0; round < kServos; ++round) {
    bool held = false;
    for (int k = 0; k < kServos; ++k) {
      const int r = w.row[k];
      if (d->efc_frictionloss[r] == kHeldForceBound) continue;
      const double v = d->qvel[s.qvel[k]], v_end = v + h * d->qacc[s.qvel[k]];
      // each side's slack a fraction of its own limit (ctrlrange need not be symmetric)
      const double hi = s.velocity_hi[k] * (1 + kVelocityLimitSlack);
      const double lo = s.velocity_lo[k] * (1 + kVelocityLimitSlack);
      const double limit = v_end > hi ? s.velocity_hi[k] : v_end < lo ? s.velocity_lo[k] : v_end;
      if (limit == v_end) continue;
      d->efc_aref[r] = (limit - v) / h;
      d->efc_frictionloss[r] = kHeldForceBound;
      // a limit is hard, as DART's: the row's softness (its regulariser) a hundredth
      d->efc_R[r] *= kHeldRowSoftness;
      d->efc_D[r] = 1 / d->efc_R[r];
      held = true;
    }
    if (!held) break;
    held_any = true;
    std::copy(w.warmstart.begin(), w.warmstart.end(), d->qacc_warmstart);
    mj_fwdConstraint(m, d);
  }
  w.held_steps += held_any;
  for (int i = 0; i < nv; ++i) {
    if (mju_isBad(d->qacc[i])) {
      mj_checkAcc(m, d);  // resets d and counts the warning, as mj_step does
      return;
    }
  }

  // the servo's force: its row's, or its effort where a velocity limit supplies the rest
  for (int k = 0; k < kServos; ++k) {
    d->actuator_force[s.actuator[k]] =
        std::clamp(d->efc_force[w.row[k]], s.force_lo[k], s.force_hi[k]);
  }
  mj_Euler(m, d);
}

}  // namespace ruda
