// Replaying a genome for viewing: its evaluation, and every state the robot passed through.
#pragma once

#include <mujoco/mujoco.h>

#include <span>
#include <vector>

#include "engine/episode.h"
#include "engine/episode_simulator.h"
#include "engine/evaluation.h"

namespace ruda {

struct Replay {
  EvaluationResult result;  // the first episode's result, exactly what an evaluation returns
  int nq = 0;
  double timestep = 0;
  std::vector<double> qpos;  // (states x nq): the start, then the state after every step

  int states() const { return nq ? static_cast<int>(qpos.size() / nq) : 0; }
  const double* state(int i) const { return qpos.data() + static_cast<std::size_t>(i) * nq; }
  // the state nearest to time t (clamped to the last one)
  int state_at(double t) const;
  double seconds() const { return (states() - 1) * timestep; }
};

// simulates the genome for at least `seconds`: the first episode exactly as an evaluation does,
// then (for longer replays of a valid episode) further episodes continuing from where the robot
// stopped. safe from many threads at once, each with its own d
Replay replay_genome(const mjModel* m, const EpisodePlan& plan, mjData* d,
                     std::span<const double> genome, double seconds);

// the same on any engine (episode_simulator.h: DART's states in MuJoCo's layout, so the
// renderer draws them as it draws MuJoCo's); plan.timestep must be the engine's
Replay replay_genome(EpisodeSimulator& sim, const EpisodePlan& plan, std::span<const double> genome,
                     double seconds);

}  // namespace ruda
