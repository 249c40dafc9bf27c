#include "engine/batch_evaluator.h"

#include <omp.h>

#include <stdexcept>

namespace ruda {

BatchEvaluator::BatchEvaluator(const mjModel* m, int threads)
    : model_(m),
      plan_(make_episode_plan(m)),
      threads_(threads > 0 ? threads : omp_get_max_threads()) {
  install_mujoco_handlers();
  for (int t = 0; t < threads_; ++t) data_.push_back(make_data(m));
  dispatcher_ = std::thread([this] { dispatch_loop(); });
}

BatchEvaluator::~BatchEvaluator() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  cv_.notify_all();
  dispatcher_.join();
}

void BatchEvaluator::submit(std::span<const Genome> genomes) {
  if (outstanding_ != 0) throw std::logic_error("submit() before the previous batch was drained");
  std::unique_lock lock(mutex_);
  // the dispatcher may still be leaving the parallel region of the last batch
  cv_.wait(lock, [this] { return !busy_; });
  batch_.assign(genomes.begin(), genomes.end());
  outstanding_ = batch_.size();
  busy_ = !batch_.empty();
  lock.unlock();
  cv_.notify_all();
}

bool BatchEvaluator::next(EvaluationResult& result) {
  if (outstanding_ == 0) return false;
  result = queue_.pop();
  --outstanding_;
  return true;
}

void BatchEvaluator::dispatch_loop() {
  for (;;) {
    std::unique_lock lock(mutex_);
    cv_.wait(lock, [this] { return stop_ || busy_; });
    if (stop_) return;
    lock.unlock();

    const long n = static_cast<long>(batch_.size());
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
    for (long i = 0; i < n; ++i) {
      mjData* d = data_[omp_get_thread_num()].get();
      queue_.push(run_episode(model_, plan_, d, batch_[i], i));
    }

    lock.lock();
    busy_ = false;
    lock.unlock();
    cv_.notify_all();
  }
}

}  // namespace ruda
