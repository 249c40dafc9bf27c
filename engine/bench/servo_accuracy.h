// The servo step's accuracy on given controllers, measured on its own terms: the effort limit
// held, the command tracked within a step where the force is not saturated, how often and how
// fast a load back-drives a joint past its velocity limit, what the solver spent, and where the
// episodes end (to compare two models or settings on the same controllers).
#pragma once

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/util/genome.h"

namespace ruda {

struct ServoAccuracy {
  long episodes = 0, steps = 0;
  // every servo of every step
  double max_force = 0;    // N·m, largest |force| (the effort limit: 4)
  double max_command = 0;  // rad/s, largest |command| after clipping (the velocity limit: 5)
  // |velocity at the step's end - command| of the servo-steps whose force is below 99.9 % of
  // the effort: what the servo's constraint row leaves of the command (rad/s)
  double tracking_mean = 0, tracking_p99 = 0, tracking_max = 0;
  double unsaturated_share = 0;  // of servo-steps, those tracked
  // steps that end with a joint past its velocity limit (servo_step.h's slack), and the
  // largest joint speed of any step (rad/s)
  double backdriven_share = 0;
  double max_joint_speed = 0;
  double solver_iterations = 0;  // per step
  double steps_per_s = 0;        // all threads, the episodes' wall time
  // per controller, in input order: final x, y (m), the paper's yaw (rad), mean duty factor
  std::vector<double> final_x, final_y, final_yaw, mean_duty;
};

// runs each genome's episode on m (its own servo settings) over `threads` threads; the figures
// do not depend on the thread count
ServoAccuracy measure_servo_accuracy(const mjModel* m, const std::vector<Genome>& genomes,
                                     int threads);

// the same controllers on one model or more: the first model's figures beside the others', and
// where the episodes end compared by KS (first against second)
struct ServoComparison {
  std::string controllers;          // in words
  std::vector<std::string> models;  // model files, one per row
  std::vector<ServoAccuracy> rows;
};
// {"controllers", "episodes", "model": {...}, "against": {...}, "ks": {...}}
void to_json(nlohmann::json& j, const ServoComparison& c);
// a Markdown table, a column per model, and the KS line
std::string servo_comparison_table(const ServoComparison& c);

}  // namespace ruda
