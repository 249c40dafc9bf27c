// The distributed evaluator, on rank 0 of an MPI job: the same interface as the local one, its
// work done by the worker ranks (mpi_worker.h).
//
// submit() hands the batch to a communication thread, which keeps every worker supplied with
// genomes (its threads plus enough queued to last while a result travels back and a refill
// out; near a batch's end only idle threads get more, so no worker holds queued genomes while
// another has nothing) and receives their results, each message holding what a worker finished
// in a while. next() takes them on the caller's thread, a message's worth at a time. How often
// rank 0 looks, how long workers gather results and how deep their queues are follow the
// evaluations' measured length (Pace in the .cc). A worker that holds genomes and sends
// nothing for `timeout_s` is reported by name (rank, host) and the job must end.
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
#include "engine/mpi/mpi_messages.h"

namespace ruda {

class MpiChannel;
struct IncomingMessage;

class MpiEvaluator : public Evaluator {
 public:
  // every worker loads model_path (an MJCF each must see with the same bytes) with timestep
  // (0: the model's own) and answers with its thread count; throws std::runtime_error naming
  // the first rank that could not, or did not answer within timeout_s. call on rank 0 of a job
  // with workers, with only one MpiEvaluator at a time. episode_seconds: see shorten_episodes
  MpiEvaluator(const std::string& model_path, double timestep, double timeout_s,
               double episode_seconds = 0);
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
    std::string name;              // "MPI rank R on HOST", for errors
    std::int64_t outstanding = 0;  // genomes sent, results not yet back
    double worker_busy_s = 0;
    double evaluation_s = 0;  // wall seconds of one of its evaluations (a running mean; 0: none)
    std::chrono::steady_clock::time_point last_heard;
  };
  struct Pace;
  void wait_until_ready();
  void communicate();
  void take_batch();
  Pace pace() const;
  void receive_results();
  void receive(const IncomingMessage& m);
  static double hold_time(const WorkerState& w, const Pace& p);
  static std::int64_t queue_depth(const WorkerState& w, const Pace& p, double hold_s);
  void top_up(const Pace& p);
  void check_timeouts();
  std::chrono::microseconds wait_time(const Pace& p) const;
  bool publish();
  void fail(std::string error);
  void take_arrived();

  std::unique_ptr<MpiChannel> channel_;       // used only by the communication thread after setup
  std::unique_ptr<IncomingMessage> message_;  // its receive buffer
  std::vector<WorkerState> workers_;
  int total_threads_ = 0;
  double timeout_s_;
  std::uint64_t session_;

  // shared under mutex_: the batch (wake_ tells the communication thread of a new one), the
  // results arrived (ready_ tells the caller), the error, the traffic
  mutable std::mutex mutex_;
  std::condition_variable wake_, ready_;
  bool stop_ = false;
  std::shared_ptr<const std::vector<Genome>> batch_;
  std::uint64_t batch_id_ = 0;
  std::vector<EvaluationResult> arrived_;
  bool failed_ = false;
  std::string error_;
  MpiTraffic traffic_;

  // the communication thread's own: its view of the batch, the results it has not yet handed
  // over (with the traffic they brought)
  std::shared_ptr<const std::vector<Genome>> current_;
  std::uint64_t current_id_ = 0;
  std::size_t next_unsent_ = 0, received_ = 0;
  std::size_t next_worker_ = 0;
  ResultsMessage incoming_;  // its results: those not yet handed over
  std::int64_t incoming_evaluations_ = 0, incoming_wakes_ = 0, incoming_messages_ = 0;
  double incoming_worker_busy_s_ = 0;
  double cpu_start_ = 0;

  // the caller's: the results taken from arrived_, handed out one by one
  std::vector<EvaluationResult> taken_;
  std::size_t next_taken_ = 0;
  std::size_t outstanding_ = 0;
  std::thread communicator_;
};

}  // namespace ruda
