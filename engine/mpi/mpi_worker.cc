#include "engine/mpi/mpi_worker.h"

#include <concurrentqueue/blockingconcurrentqueue.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "engine/episode.h"
#include "engine/mpi/mpi_channel.h"
#include "engine/mpi/mpi_messages.h"
#include "engine/mpi/mpi_session.h"
#include "engine/mujoco_model.h"
#include "engine/result_queue.h"

namespace ruda {
namespace {

struct WorkItem {
  std::int64_t index = 0;
  Genome genome;
};

// the OpenMP team of one session: threads take genomes as they come and push results
class SimulationTeam {
 public:
  SimulationTeam(ModelPtr model, EpisodePlan plan, int threads)
      : model_(std::move(model)), plan_(std::move(plan)), threads_(threads) {
    for (int t = 0; t < threads_; ++t) data_.push_back(make_data(model_.get()));
    runner_ = std::thread([this] { run(); });
  }
  ~SimulationTeam() {
    stop_.store(true);
    runner_.join();
  }
  SimulationTeam(const SimulationTeam&) = delete;
  SimulationTeam& operator=(const SimulationTeam&) = delete;

  void add(WorkItem&& item) { work_.enqueue(std::move(item)); }
  ResultQueue& results() { return results_; }
  int threads() const { return threads_; }

 private:
  void run() {
#pragma omp parallel num_threads(threads_)
    {
      mjData* d = data_[omp_get_thread_num()].get();
      WorkItem item;
      while (!stop_.load()) {
        // a timed wait, so that a stop is seen within 10 ms by an idle thread
        if (!work_.wait_dequeue_timed(item, std::chrono::milliseconds(10))) continue;
        results_.push(run_episode(model_.get(), plan_, d, item.genome, item.index));
      }
    }
  }

  ModelPtr model_;
  EpisodePlan plan_;
  int threads_;
  std::vector<DataPtr> data_;
  moodycamel::BlockingConcurrentQueue<WorkItem> work_;
  ResultQueue results_;
  std::atomic<bool> stop_{false};
  std::thread runner_;
};

class Worker {
 public:
  explicit Worker(int threads)
      : threads_(threads > 0 ? threads : omp_get_max_threads()),
        name_("MPI rank " + std::to_string(mpi_world().rank)) {}

  // MPI cannot wake a thread without spinning, so this one polls, and each waking costs ~10 us
  // of CPU. while its threads have genomes it wakes when a result is finished (then looks for
  // more genomes at once) or after 20 ms: rank 0 keeps a genome queued behind each thread, so a
  // refill that waits for the next result leaves a thread idle for microseconds at most. with
  // nothing to do it looks every millisecond, so that a new batch starts at once
  void serve() {
    for (;;) {
      if (team_) {
        forward_results(outstanding_ > 0 ? std::chrono::milliseconds(20)
                                         : std::chrono::milliseconds(1));
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      channel_.poll_sends();
      std::optional<IncomingMessage> m = channel_.receive(0);
      if (m && m->tag == kShutdownTag) {
        // rank 0 has every result, so every send is done; MPI frees their requests here
        channel_.poll_sends();
        return;
      }
      if (m) handle(*m);
    }
  }

 private:
  // sends what the team has finished, waiting up to `wait` for a first result
  void forward_results(std::chrono::milliseconds wait) {
    std::optional<EvaluationResult> r = team_->results().pop(wait);
    if (!r) return;
    std::vector<EvaluationResult> done;
    done.push_back(std::move(*r));
    while ((r = team_->results().try_pop())) done.push_back(std::move(*r));
    outstanding_ -= static_cast<std::int64_t>(done.size());
    const double busy_s = thread_cpu_seconds() - session_cpu_s_;
    channel_.send(0, kResultsTag, encode_results(session_, batch_, busy_s, done));
  }

  void handle(const IncomingMessage& m) {
    if (m.tag == kSetupTag) {
      setup(decode_setup(m.bytes, "rank 0"));
    } else if (m.tag == kChunkTag) {
      ChunkMessage c = decode_chunk(m.bytes, "rank 0");
      if (c.session != session_ || !team_) {
        throw std::runtime_error(name_ + ": genomes for a session it was not set up for");
      }
      // rank 0 sends a batch only once it has every result of the one before
      if (c.batch != batch_ && outstanding_ != 0) {
        throw std::runtime_error(name_ + ": a new batch while the last one is unfinished");
      }
      batch_ = c.batch;
      outstanding_ += static_cast<std::int64_t>(c.genomes.size());
      for (std::size_t i = 0; i < c.genomes.size(); ++i) {
        team_->add({c.first_index + static_cast<std::int64_t>(i), std::move(c.genomes[i])});
      }
    } else {
      throw std::runtime_error(name_ + ": unexpected message (tag " + std::to_string(m.tag) + ")");
    }
  }

  // a new session drops the last one's team with any work it had left: rank 0 abandoned it
  void setup(const SetupMessage& s) {
    team_.reset();
    session_ = s.session;
    outstanding_ = 0;
    session_cpu_s_ = thread_cpu_seconds();
    ReadyMessage reply{s.session, threads_, mpi_world().host, ""};
    try {
      if (model_file_hash(s.model_path) != s.model_hash) {
        throw std::runtime_error(s.model_path + " is missing or differs from rank 0's copy");
      }
      ModelPtr model = load_model(s.model_path);
      EpisodePlan plan = make_episode_plan(model.get(), s.timestep);
      team_ = std::make_unique<SimulationTeam>(std::move(model), std::move(plan), threads_);
    } catch (const std::exception& e) {
      reply.error = e.what();
    }
    channel_.send(0, reply.error.empty() ? kReadyTag : kFailedTag, encode_ready(reply));
  }

  int threads_;
  std::string name_;
  MpiChannel channel_;
  std::unique_ptr<SimulationTeam> team_;
  std::uint64_t session_ = 0, batch_ = 0;
  std::int64_t outstanding_ = 0;
  double session_cpu_s_ = 0;  // this thread's CPU time when the session began
};

}  // namespace

void serve_mpi_worker(int threads) {
  install_mujoco_handlers();
  Worker(threads).serve();
}

}  // namespace ruda
