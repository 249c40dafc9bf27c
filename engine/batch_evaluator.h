// The local evaluator: OpenMP workers, one mjData each, over one shared mjModel.
//
// submit() -> dispatcher thread -> OpenMP team (dynamic schedule, one genome per work item)
//          -> ResultQueue (lock-free) -> next() on the caller's thread
#pragma once

#include <mujoco/mujoco.h>

#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/episode.h"
#include "engine/evaluator.h"
#include "engine/mujoco_model.h"
#include "engine/result_queue.h"

namespace ruda {

class BatchEvaluator : public Evaluator {
 public:
  // m must outlive the evaluator and is only read; threads <= 0 means OpenMP's default.
  // throws MujocoError when m is not a usable hexapod (see make_episode_plan)
  BatchEvaluator(const mjModel* m, int threads);
  ~BatchEvaluator() override;
  BatchEvaluator(const BatchEvaluator&) = delete;
  BatchEvaluator& operator=(const BatchEvaluator&) = delete;

  void submit(std::span<const Genome> genomes) override;
  bool next(EvaluationResult& result) override;
  int concurrency() const override { return threads_; }

  const EpisodePlan& plan() const { return plan_; }

 private:
  void dispatch_loop();

  const mjModel* model_;
  EpisodePlan plan_;
  int threads_;
  std::vector<DataPtr> data_;  // one per OpenMP thread
  ResultQueue queue_;

  // guarded by mutex_: the batch handed to the dispatcher and its state
  std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<Genome> batch_;
  bool busy_ = false;  // the dispatcher holds a batch
  bool stop_ = false;

  size_t outstanding_ = 0;  // results of the current batch not yet returned by next()
  std::thread dispatcher_;
};

}  // namespace ruda
