// Evaluation results as JSON (ruda eval's output).
#pragma once

#include <nlohmann/json.hpp>

#include "engine/evaluation.h"

namespace ruda {

// every field of r; streams as 18 arrays of 30 samples in stream order
nlohmann::json result_to_json(const EvaluationResult& r);

// the pose as {"x", "y", "z", "roll", "pitch", "yaw", "up_z"} (evaluation.h says which angles)
nlohmann::json pose_to_json(const Pose& p);

}  // namespace ruda
