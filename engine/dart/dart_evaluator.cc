#include "engine/dart/dart_evaluator.h"

#include <omp.h>

namespace ruda {

DartEvaluator::DartEvaluator(const mjModel* m, std::shared_ptr<const DartModel> model, int threads)
    : model_(std::move(model)), plan_(make_episode_plan(m, model_->timestep())) {
  const int n = threads > 0 ? threads : omp_get_max_threads();
  for (int t = 0; t < n; ++t) simulators_.push_back(model_->make_simulator());
}

void DartEvaluator::submit(std::span<const Genome> genomes) {
  results_.assign(genomes.size(), {});
  next_ = 0;
  const long n = static_cast<long>(genomes.size());
  // each result lands in its slot: the batch is the same on any number of threads
#pragma omp parallel for num_threads(concurrency()) schedule(dynamic, 1)
  for (long i = 0; i < n; ++i) {
    results_[i] = run_episode(*simulators_[omp_get_thread_num()], plan_, genomes[i], i);
  }
}

bool DartEvaluator::next(EvaluationResult& result) {
  if (next_ >= results_.size()) return false;
  result = std::move(results_[next_++]);
  return true;
}

}  // namespace ruda
