#include "tasks/hexapod/hexapod_scorer.h"

namespace ruda {

Individual individual_from_result(const EvaluationResult& r, const FitnessFunction& fitness,
                                  const DescriptorFunction& descriptor) {
  Individual ind;
  ind.observation.assign(r.streams.begin(), r.streams.end());
  ind.features.reserve(kFeatureCount);
  for (const Pose* p : {&r.final_pose, &r.final_pose_initial}) {
    ind.features.insert(ind.features.end(), {p->x, p->y, p->z, p->roll, p->pitch, p->yaw});
  }
  ind.features.insert(ind.features.end(), r.duty_factor.begin(), r.duty_factor.end());
  ind.features.insert(ind.features.end(), r.body_orientation.begin(), r.body_orientation.end());
  ind.features.insert(ind.features.end(), {r.max_joint_speed, r.max_joint_torque});
  ind.features.push_back(r.final_pose.up_z);
  ind.fitness = fitness ? fitness(r) : kNoFitness;
  if (descriptor) ind.hand_descriptor = descriptor(r);
  return ind;
}

bool HexapodScorer::next(Scored& scored) {
  EvaluationResult r;
  if (!evaluator_.next(r)) return false;
  scored = Scored{};
  scored.index = r.index;
  scored.valid = r.valid();
  scored.reason = r.reason;
  if (scored.valid) scored.individual = individual_from_result(r, fitness_, descriptor_);
  return true;
}

}  // namespace ruda
