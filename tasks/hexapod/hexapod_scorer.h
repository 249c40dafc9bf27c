// Binds the simulation to the QD loop: the engine's evaluator, seen as a QD scorer.
#pragma once

#include <functional>

#include "engine/evaluator.h"
#include "qd/scorer.h"

namespace ruda {

// the task's view of one evaluation: its fitness (kNoFitness for none) and its hand-coded
// descriptor (empty for none)
using FitnessFunction = std::function<double(const EvaluationResult&)>;
using DescriptorFunction = std::function<Eigen::VectorXd(const EvaluationResult&)>;

// Individual::features layout, for every task: final pose (x y z roll pitch yaw), final pose in
// the initial frame (same order), duty factor (6), body orientation (6), the servos' extremes
// (max joint speed in rad/s, max actuator force in N·m), the final up axis's z (up_z)
inline constexpr int kFeatureFinalPose = 0;
inline constexpr int kFeatureFinalPoseInitial = 6;
inline constexpr int kFeatureDutyFactor = 12;
inline constexpr int kFeatureBodyOrientation = 18;
inline constexpr int kFeatureServoExtremes = 24;
inline constexpr int kFeatureUpZ = 26;
inline constexpr int kFeatureCount = 27;

// the Individual an evaluation result makes (genome left empty: the loop sets it)
Individual individual_from_result(const EvaluationResult& r, const FitnessFunction& fitness,
                                  const DescriptorFunction& descriptor);

class HexapodScorer : public Scorer {
 public:
  // evaluator must outlive the scorer; fitness and descriptor may be empty functions
  HexapodScorer(Evaluator& evaluator, FitnessFunction fitness, DescriptorFunction descriptor)
      : evaluator_(evaluator), fitness_(std::move(fitness)), descriptor_(std::move(descriptor)) {}

  void submit(std::span<const Genome> genomes) override { evaluator_.submit(genomes); }
  // converts each result as it arrives, while the other workers keep simulating
  bool next(Scored& scored) override;

 private:
  Evaluator& evaluator_;
  FitnessFunction fitness_;
  DescriptorFunction descriptor_;
};

}  // namespace ruda
