// MuJoCo seen as an episode simulator (episode_simulator.h): one mjData's own arrays, stepped by
// the servo step (servo_step.h), its contacts by the contact rule, its warnings as statuses.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "engine/episode.h"
#include "engine/servo_step.h"

namespace ruda {

class MujocoSimulator final : public EpisodeSimulator {
 public:
  // m, plan and d must outlive the simulator; d is this simulator's alone while it steps
  MujocoSimulator(const mjModel* m, const EpisodePlan& plan, mjData* d)
      : m_(m), plan_(plan), d_(d) {}
  // a full reset (warm-start included) makes the episode independent of d's past
  void reset() override { mj_resetData(m_, d_); }
  void prepare() override { mj_forward(m_, d_); }
  void step() override { servo_step(m_, d_, plan_.servo, servo_); }
  double actuator_force(int a) const override { return d_->actuator_force[a]; }
  int nq() const override { return m_->nq; }
  const double* qpos() const override { return d_->qpos; }
  const double* qvel() const override { return d_->qvel; }
  double* ctrl() override { return d_->ctrl; }
  double time() const override { return d_->time; }
  int contacts(std::array<bool, kLegs>& touching) const override;
  Status trouble(std::string* reason) const override;

  // what the steps so far cost and met: solver iterations, back-driven joints (servo_step.h)
  const ServoWorkspace& servo() const { return servo_; }

 private:
  const mjModel* m_;
  const EpisodePlan& plan_;
  mjData* d_;
  ServoWorkspace servo_;
};

}  // namespace ruda
