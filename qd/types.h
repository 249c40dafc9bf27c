// The QD vocabulary, defined once.
//
//   genome       the parameters variation acts on (a controller's 308 weights)
//   observation  what an evaluation recorded for the encoder (the 18 x 30 sensory streams, flat)
//   descriptor   a point in behaviour space: learned from the observation, its stream means, or
//                hand-coded by the task
//   fitness      how well an individual does its QD task; absent (kNoFitness) for the variants
//                that have none (RUDA, R-MeS), which then compete on novelty alone
//   novelty      mean distance to the k nearest elites, seen from the individual
//   elite        an individual held by the archive
//   features     task data kept with an elite and never read by QD code (final pose, ...)
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/util/genome.h"

namespace ruda {

// row-major matrices: one row per individual, contiguous, as the k-NN loops read them
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

inline constexpr double kNoFitness = std::numeric_limits<double>::quiet_NaN();

// what the QD code needs of one evaluation
struct Individual {
  Genome genome;
  std::vector<double> observation;  // flat; (18 x 30) stream-major for the hexapod
  std::vector<double> features;     // task data, opaque to QD code
  Eigen::VectorXd hand_descriptor;  // the task's hand-coded descriptor (may be empty)
  double fitness = kNoFitness;
  std::int64_t id = -1;  // unique over the run: order of creation
  // the latent a learned source last gave this individual and the encoder revision it came
  // from (0: none); a cache that travels with the individual, never saved (descriptor_source.h)
  mutable Eigen::VectorXd cached_latent;
  mutable std::uint64_t cached_latent_revision = 0;
};

}  // namespace ruda
