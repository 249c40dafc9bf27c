#include "engine/replay.h"

#include <algorithm>
#include <cmath>

namespace ruda {

int Replay::state_at(double t) const {
  const long i = std::lround(t / timestep);
  return static_cast<int>(std::clamp<long>(i, 0, states() - 1));
}

namespace {

// episode(start, trace) runs one episode on the replay's engine
template <typename Episode>
Replay replay_with(int nq, const EpisodePlan& plan, double seconds, Episode&& episode) {
  Replay r;
  r.nq = nq;
  r.timestep = plan.timestep;
  r.result = episode(EpisodeStart::kReset, &r.qpos);
  // an invalid episode ended early: there is nothing trustworthy to continue from
  while (r.result.status == Status::kValid && r.seconds() < seconds - 0.5 * plan.timestep) {
    std::vector<double> more;
    EvaluationResult next = episode(EpisodeStart::kContinue, &more);
    // the continued episode's first state is the previous episode's last one
    r.qpos.insert(r.qpos.end(), more.begin() + r.nq, more.end());
    if (next.status != Status::kValid) break;
  }
  return r;
}

}  // namespace

Replay replay_genome(const mjModel* m, const EpisodePlan& plan, mjData* d,
                     std::span<const double> genome, double seconds) {
  return replay_with(m->nq, plan, seconds, [&](EpisodeStart start, std::vector<double>* trace) {
    return run_episode(m, plan, d, genome, 0, start, trace);
  });
}

Replay replay_genome(EpisodeSimulator& sim, const EpisodePlan& plan, std::span<const double> genome,
                     double seconds) {
  return replay_with(sim.nq(), plan, seconds, [&](EpisodeStart start, std::vector<double>* trace) {
    return run_episode(sim, plan, genome, 0, start, trace);
  });
}

}  // namespace ruda
