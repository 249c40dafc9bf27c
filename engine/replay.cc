#include "engine/replay.h"

#include <algorithm>
#include <cmath>

namespace ruda {

int Replay::state_at(double t) const {
  const long i = std::lround(t / timestep);
  return static_cast<int>(std::clamp<long>(i, 0, states() - 1));
}

Replay replay_genome(const mjModel* m, const EpisodePlan& plan, mjData* d,
                     std::span<const double> genome, double seconds) {
  Replay r;
  r.nq = m->nq;
  r.timestep = plan.timestep;
  r.result = run_episode(m, plan, d, genome, 0, EpisodeStart::kReset, &r.qpos);
  // an invalid episode ended early: there is nothing trustworthy to continue from
  while (r.result.status == Status::kValid && r.seconds() < seconds - 0.5 * plan.timestep) {
    std::vector<double> more;
    EvaluationResult next = run_episode(m, plan, d, genome, 0, EpisodeStart::kContinue, &more);
    // the continued episode's first state is the previous episode's last one
    r.qpos.insert(r.qpos.end(), more.begin() + r.nq, more.end());
    if (next.status != Status::kValid) break;
  }
  return r;
}

}  // namespace ruda
