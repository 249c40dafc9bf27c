// The distributed evaluator, on rank 0 of an MPI job: the same interface as the local one, its
// work done by the worker ranks (mpi_worker.h).
//
// submit() hands the batch to a communication thread, which keeps every worker supplied with
// genomes (its threads plus a few queued, so none waits on the network; near a batch's end only
// idle threads get more, so no worker holds queued genomes while another has nothing), receives
// results as they finish and pushes them into the same lock-free ResultQueue the local
// evaluator uses; next() pops them on the caller's thread. A worker that holds genomes and
// sends nothing for `timeout_s` is reported by name (rank, host) and the job must end.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "engine/evaluator.h"
#include "engine/mpi/make_evaluator.h"
#include "engine/result_queue.h"

namespace ruda {

class MpiChannel;

class MpiEvaluator : public Evaluator {
 public:
  // every worker loads model_path (an MJCF each must see with the same bytes) with timestep
  // (0: the model's own) and answers with its thread count; throws std::runtime_error naming
  // the first rank that could not, or did not answer within timeout_s. call on rank 0 of a job
  // with workers, with only one MpiEvaluator at a time
  MpiEvaluator(const std::string& model_path, double timestep, double timeout_s);
  ~MpiEvaluator() override;
  MpiEvaluator(const MpiEvaluator&) = delete;
  MpiEvaluator& operator=(const MpiEvaluator&) = delete;

  void submit(std::span<const Genome> genomes) override;
  // throws std::runtime_error when a worker failed or stopped answering
  bool next(EvaluationResult& result) override;
  int concurrency() const override { return total_threads_; }

  MpiTraffic traffic() const;

 private:
  struct WorkerState {
    int rank = 0;
    int threads = 0;
    std::string host;
    std::int64_t outstanding = 0;  // genomes sent, results not yet back
    double worker_busy_s = 0;
    std::chrono::steady_clock::time_point last_heard;
  };
  void communicate();
  bool top_up();
  bool receive_results();
  void check_timeouts();
  void fail(std::string error);

  std::unique_ptr<MpiChannel> channel_;  // used only by the communication thread after setup
  std::vector<WorkerState> workers_;
  int total_threads_ = 0;
  double timeout_s_;
  std::uint64_t session_;
  ResultQueue queue_;

  // the batch, handed over under mutex_; wake_ tells the communication thread of it
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::shared_ptr<const std::vector<Genome>> batch_;
  std::uint64_t batch_id_ = 0;
  std::string error_;
  MpiTraffic traffic_;

  // the communication thread's view of the batch
  std::shared_ptr<const std::vector<Genome>> current_;
  std::uint64_t current_id_ = 0;
  std::size_t next_unsent_ = 0, received_ = 0;
  std::size_t next_worker_ = 0;

  std::size_t outstanding_ = 0;  // next()'s count for the caller
  std::atomic<bool> failed_{false};
  std::thread communicator_;
};

}  // namespace ruda
