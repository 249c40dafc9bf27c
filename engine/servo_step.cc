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
  // the solver's start: MuJoCo warm-starts from the last step's accelerations (or qacc_smooth,
  // whichever costs less); a servo's is replaced by the one that reaches its command, which the
  // solution takes whenever the servo is within its effort. The same problem and optimum (from
  // one state the two starts' accelerations agree to 1e-9 rad/s²); Newton gets there in about
  // half the iterations (models/README.md)
  if (s.warm_start) {
    for (int k = 0; k < kServos; ++k) d->qacc_warmstart[s.qvel[k]] = d->efc_aref[w.row[k]];
  }
  mj_fwdConstraint(m, d);
  ++w.steps;
  w.solver_iterations += d->solver_iter;
  // no velocity-limit constraint, as the lab's DART 6.9 (servo_step.h): count the steps in which a
  // load back-drives a joint past its limit
  for (int k = 0; k < kServos; ++k) {
    const double v_end = d->qvel[s.qvel[k]] + h * d->qacc[s.qvel[k]];
    if (v_end > s.velocity_hi[k] * (1 + kVelocityLimitSlack) ||
        v_end < s.velocity_lo[k] * (1 + kVelocityLimitSlack)) {
      ++w.backdriven_steps;
      break;
    }
  }
  for (int i = 0; i < nv; ++i) {
    if (mju_isBad(d->qacc[i])) {
      mj_checkAcc(m, d);  // resets d and counts the warning, as mj_step does
      return;
    }
  }

  // the servo's force: its row's, within the effort limits
  for (int k = 0; k < kServos; ++k) {
    d->actuator_force[s.actuator[k]] =
        std::clamp(d->efc_force[w.row[k]], s.force_lo[k], s.force_hi[k]);
  }
  mj_Euler(m, d);
}

ServoSolverSettings servo_solver_settings(const mjModel* m, const ServoParameters& servo) {
  ServoSolverSettings s;
  s.warm_start = servo.warm_start;
  const mjOption& o = m->opt;
  s.solver = o.solver == mjSOL_NEWTON ? "Newton" : o.solver == mjSOL_CG ? "CG" : "PGS";
  s.iterations = o.iterations;
  s.tolerance = o.tolerance;
  s.jacobian = o.jacobian == mjJAC_DENSE ? "dense" : o.jacobian == mjJAC_SPARSE ? "sparse" : "auto";
  s.collision = o.collision == mjCOL_ALL    ? "all"
                : o.collision == mjCOL_PAIR ? "predefined"
                                            : "dynamic";
  s.cone = o.cone == mjCONE_PYRAMIDAL ? "pyramidal" : "elliptic";
  return s;
}

}  // namespace ruda
