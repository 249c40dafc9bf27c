#include "engine/make_evaluator.h"

#include "engine/batch_evaluator.h"
#include "engine/episode.h"
#include "engine/mpi_session.h"
#ifdef RUDA_HAVE_MPI
#include "engine/mpi_evaluator.h"
#endif

namespace ruda {

std::unique_ptr<Evaluator> make_evaluator(const mjModel* m, const std::string& model_path,
                                          int threads) {
#ifdef RUDA_HAVE_MPI
  if (mpi_has_workers()) {
    make_episode_plan(m);  // the model's errors are found here, before any worker sees it
    return std::make_unique<MpiEvaluator>(model_path, 0, mpi_timeout());
  }
#else
  static_cast<void>(model_path);
#endif
  return std::make_unique<BatchEvaluator>(m, threads);
}

}  // namespace ruda
