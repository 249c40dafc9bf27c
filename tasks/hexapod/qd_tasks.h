// The hand-coded QD tasks (the paper's Table 2): a descriptor and a fitness per downstream task.
//
//   navigation  descriptor (x_T, y_T); fitness -|wrap(yaw_T - beta)|, the orientation error of
//               a circular trajectory to (x_T, y_T) (Cully 2013)
//   forward     descriptor: duty factor of each leg (6); fitness x_T
//   halfroll    descriptor (yaw_T, roll_T); fitness -|pitch_T + pi/2|
#pragma once

#include <string>
#include <vector>

#include "engine/evaluation.h"
#include "tasks/hexapod/hexapod_scorer.h"

namespace ruda {

enum class TaskKind { kNavigation, kForward, kHalfRoll };

// "navigation", "forward" or "halfroll"; throws std::invalid_argument for anything else
TaskKind parse_task(const std::string& name);
const char* task_name(TaskKind task);
// every task's name: navigation, forward, halfroll
std::vector<std::string> task_names();

struct QdTask {
  TaskKind kind;
  int descriptor_dimension;
  FitnessFunction fitness;
  DescriptorFunction descriptor;
  std::size_t default_target;  // N_target: 1500 for navigation, 5000 otherwise
};

QdTask make_qd_task(TaskKind task);

// the orientation error fitness for a final position (x, y) and yaw in the initial frame
double circular_orientation_fitness(double x, double y, double yaw);

}  // namespace ruda
