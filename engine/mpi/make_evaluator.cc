#include "engine/mpi/make_evaluator.h"

#include <cmath>

#include "engine/batch_evaluator.h"
#include "engine/episode.h"
#include "engine/mpi/mpi_session.h"

namespace ruda {

std::unique_ptr<Evaluator> make_evaluator(const mjModel* m, const std::string& model_path,
                                          int threads) {
  if (mpi_has_workers()) {
    make_episode_plan(m);  // the model's errors are found here, before any worker sees it
    return make_mpi_evaluator(model_path, mpi_timeout());
  }
  return std::make_unique<BatchEvaluator>(m, threads);
}

void shorten_episodes(EpisodePlan& plan, double seconds) {
  if (!(seconds > 0) || seconds >= plan.total_steps * plan.timestep) return;
  plan.total_steps = std::max(1, static_cast<int>(std::lround(seconds / plan.timestep)));
}

}  // namespace ruda
