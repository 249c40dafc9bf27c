// Evaluation results as a dict of numpy arrays, one row per genome, and back.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "engine/evaluation.h"

namespace ruda::python {

// every field ruda eval writes (engine/result_json.cc), under the same names: status, valid,
// reason, final_pose and final_pose_initial_frame (N x 6: x y z roll pitch yaw), duty_factor,
// body_orientation (N x 6), steps, mean_contacts, airborne, max_joint_speed, max_joint_torque (N),
// streams (N x 18 x 30); results in batch order
pybind11::dict results_to_dict(const std::vector<EvaluationResult>& results);

// the results a mapping describes: final_pose, final_pose_initial_frame (or final_pose_initial,
// as a run's archive/ names it), duty_factor and body_orientation (N x 6), and valid (N, optional:
// all valid); max_joint_speed / max_joint_torque or servo_extremes (N x 2) when present.
// throws KeyError or ValueError naming the field
std::vector<EvaluationResult> results_from_mapping(const pybind11::object& results);

// an array's shape as numpy prints it: "(2, 308)", "(308,)"
std::string shape_text(const pybind11::array& a);

}  // namespace ruda::python
