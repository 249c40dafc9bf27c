// ruda compare's work: the same controllers on MuJoCo and DART at each timestep asked for, their
// differences, each engine's speed measured side by side, and the reference cases.
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <string>
#include <vector>

#include "engine/dart/dart_backend.h"
#include "engine/evaluation.h"
#include "tasks/compare/comparison_statistics.h"
#include "tasks/compare/reference_cases.h"

namespace ruda {

struct CompareOptions {
  std::vector<double> timesteps;  // empty: the model's
  DartOptions dart;  // DART's collision detector and floor (its timestep is each of timesteps)
  int threads = 0;   // both engines; 0: every core
};

// one engine's rate on the set: simulated steps and evaluations per second of wall time
struct EngineSpeed {
  double mujoco_steps_per_s = 0, dart_steps_per_s = 0;
  double mujoco_evals_per_s = 0, dart_evals_per_s = 0;
  double ratio() const { return dart_steps_per_s > 0 ? mujoco_steps_per_s / dart_steps_per_s : 0; }
};

struct TimestepComparison {
  double timestep = 0;
  std::vector<EvaluationResult> mujoco, dart;  // in the genomes' order
  SetComparison stats;                         // a = MuJoCo, b = DART
  EngineSpeed speed;
  std::vector<ReferenceCase> reference;
};

struct CompareReport {
  std::string source;  // where the controllers came from
  std::size_t controllers = 0;
  std::string collision, floor;
  int threads = 0;
  std::vector<TimestepComparison> timesteps;
};

// runs everything; progress(done, total) counts engine runs. throws when the DART backend is
// missing or cannot translate m, or a timestep does not divide the control period
CompareReport compare_engines(const mjModel* m, const std::vector<Genome>& genomes,
                              const std::string& source, const CompareOptions& options,
                              const std::function<void(int, int)>& progress = {});

}  // namespace ruda
