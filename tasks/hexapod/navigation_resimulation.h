// Navigation by re-simulation: each action chosen from stored displacements is run for real from
// the robot's current state, and the two accounts of where the robot went are compared.
#pragma once

#include <mujoco/mujoco.h>

#include "tasks/hexapod/downstream_task.h"

namespace ruda {

struct ResimulationReport {
  double task_score = 0;  // -(mean actions per goal), as NavigationTask::task_score
  int actions = 0;        // actions simulated over all goals
  int reached = 0;        // goals reached
  // per action: |position the stored displacement predicts - position simulated|, m
  double prediction_error_mean = 0, prediction_error_max = 0;
  int invalid_actions = 0;  // episodes that went unstable (the robot then stays put)
};

// the fixed goals of `task`, reset-free, on one mjData that is never reset between actions: at
// each step the elite whose stored displacement brings the robot closest to the goal from its
// real pose is simulated from the real state. stops per goal like NavigationTask::navigate
ResimulationReport resimulate_navigation(const NavigationTask& task, const Archive& archive,
                                         const mjModel* m);

}  // namespace ruda
