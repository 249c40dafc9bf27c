#include "engine/result_json.h"

namespace ruda {

nlohmann::json pose_to_json(const Pose& p) {
  return {{"x", p.x},         {"y", p.y},     {"z", p.z},      {"roll", p.roll},
          {"pitch", p.pitch}, {"yaw", p.yaw}, {"up_z", p.up_z}};
}

nlohmann::json result_to_json(const EvaluationResult& r) {
  nlohmann::json streams = nlohmann::json::array();
  for (int s = 0; s < kStreams; ++s) {
    streams.push_back(std::vector<double>(r.streams.begin() + s * kSamples,
                                          r.streams.begin() + (s + 1) * kSamples));
  }
  nlohmann::json j = {
      {"index", r.index},
      {"status", status_name(r.status)},
      {"valid", r.valid()},
      {"final_pose", pose_to_json(r.final_pose)},
      {"final_pose_initial_frame", pose_to_json(r.final_pose_initial)},
      {"duty_factor", r.duty_factor},
      {"body_orientation", r.body_orientation},
      {"steps", r.steps},
      {"mean_contacts", r.mean_contacts},
      {"airborne", r.airborne},
      {"max_joint_speed", r.max_joint_speed},
      {"max_joint_torque", r.max_joint_torque},
      {"streams", streams},
  };
  if (!r.valid()) j["reason"] = r.reason;
  return j;
}

}  // namespace ruda
