// The lock-free channel from simulation workers to the consumer of their results.
#pragma once

#include <concurrentqueue/blockingconcurrentqueue.h>

#include <chrono>
#include <optional>

#include "engine/evaluation.h"

namespace ruda {

// a multi-producer, multi-consumer queue of finished evaluations (moodycamel's lock-free
// BlockingConcurrentQueue). push() and pop() are safe from any number of threads at once
class ResultQueue {
 public:
  // hands a finished evaluation over; never blocks
  void push(EvaluationResult&& result) { queue_.enqueue(std::move(result)); }

  // blocks until a result is there, or until timeout passes (then nullopt)
  std::optional<EvaluationResult> pop(std::chrono::microseconds timeout) {
    EvaluationResult r;
    if (queue_.wait_dequeue_timed(r, timeout)) return r;
    return std::nullopt;
  }

  // blocks until a result is there
  EvaluationResult pop() {
    EvaluationResult r;
    queue_.wait_dequeue(r);
    return r;
  }

  // a result if one is there now
  std::optional<EvaluationResult> try_pop() {
    EvaluationResult r;
    if (queue_.try_dequeue(r)) return r;
    return std::nullopt;
  }

  // approximate: other threads may be pushing and popping
  size_t size_approx() const { return queue_.size_approx(); }

 private:
  moodycamel::BlockingConcurrentQueue<EvaluationResult> queue_;
};

}  // namespace ruda
