#include "engine/mpi/mpi_worker.h"

#include <concurrentqueue/blockingconcurrentqueue.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include "engine/episode.h"
#include "engine/mpi/make_evaluator.h"
#include "engine/mpi/mpi_channel.h"
#include "engine/mpi/mpi_messages.h"
#include "engine/mpi/mpi_session.h"
#include "engine/mujoco_model.h"
#include "engine/util/elapsed.h"

namespace ruda {
namespace {

struct WorkItem {
  std::int64_t index = 0;
  Genome genome;
};

struct Finished {
  EvaluationResult result;
  double seconds = 0;  // the episode's wall time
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

  void add(WorkItem&& item) {
    added_.fetch_add(1);
    work_.enqueue(std::move(item));
  }
  // genomes given that no thread has taken yet
  std::int64_t unstarted() const { return added_.load() - started_.load(); }
  // whether a thread waits for a genome (or is about to take one)
  bool thread_idle() const { return started_.load() - finished_.load() < threads_; }
  // moves what the threads have finished into out (appended)
  void collect(std::vector<Finished>& out) {
    Finished f;
    while (results_.try_dequeue(f)) out.push_back(std::move(f));
  }
  // returns when a thread has finished with no genome left to take, or after timeout
  void wait_for_idle(std::chrono::microseconds timeout) { idle_.wait(timeout.count()); }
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
        started_.fetch_add(1);
        const auto start = std::chrono::steady_clock::now();
        Finished f{run_episode(model_.get(), plan_, d, item.genome, item.index), 0};
        f.seconds = seconds_since(start);
        results_.enqueue(std::move(f));
        finished_.fetch_add(1);
        // this thread will wait for genomes: rank 0 must hear of its results now
        if (unstarted() <= 0) idle_.signal();
      }
    }
  }

  ModelPtr model_;
  EpisodePlan plan_;
  int threads_;
  std::vector<DataPtr> data_;
  moodycamel::BlockingConcurrentQueue<WorkItem> work_;
  moodycamel::ConcurrentQueue<Finished> results_;
  std::atomic<std::int64_t> added_{0}, started_{0}, finished_{0};
  moodycamel::LightweightSemaphore idle_{0, 0};  // no spinning: the waiter is the MPI thread
  std::atomic<bool> stop_{false};
  std::thread runner_;
};

constexpr std::chrono::microseconds kIdleLook{1000};

class Worker {
 public:
  explicit Worker(int threads)
      : threads_(threads > 0 ? threads : omp_get_max_threads()),
        name_("MPI rank " + std::to_string(mpi_world().rank)) {}

  // MPI cannot wake a thread without spinning, so this one polls, and each waking costs ~10-40
  // us of CPU. while its threads have genomes it wakes every hold time rank 0 sets (sending
  // what they finished meanwhile as one message, and taking new genomes), and at once when a
  // thread runs out of genomes (rank 0 must then hear of it: the batch ends, or it needs more);
  // rank 0 queues enough genomes to last meanwhile. with a thread idle it looks every
  // millisecond, so that new genomes (a new batch) start at once
  void serve() {
    IncomingMessage m;
    for (;;) {
      if (team_ && outstanding_ > 0) {
        // a thread without work: more genomes may come at any moment, so look often
        team_->wait_for_idle(team_->thread_idle() ? kIdleLook : hold_);
        forward_results();
      } else {
        std::this_thread::sleep_for(kIdleLook);
      }
      channel_.poll_sends();
      while (channel_.receive(m, 0)) {
        if (m.tag == kShutdownTag) {
          // rank 0 has every result, so every send is done; MPI frees their requests here
          channel_.poll_sends();
          return;
        }
        handle(m);
      }
    }
  }

 private:
  // sends what the team has finished since the last call, if anything, as one message
  void forward_results() {
    finished_.clear();
    team_->collect(finished_);
    if (finished_.empty()) return;
    done_.clear();
    double evaluation_s = 0;
    for (Finished& f : finished_) {
      done_.push_back(std::move(f.result));
      evaluation_s += f.seconds;
    }
    outstanding_ -= static_cast<std::int64_t>(done_.size());
    const double busy_s = thread_cpu_seconds() - session_cpu_s_;
    channel_.send(0, kResultsTag, encode_results(session_, batch_, busy_s, evaluation_s, done_));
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
      hold_ = std::chrono::microseconds(
          std::clamp<std::int64_t>(std::llround(1e6 * c.hold_s), 100, 100000));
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
      shorten_episodes(plan, s.episode_seconds);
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
  std::chrono::microseconds hold_{2000};  // rank 0's, from its last chunk
  double session_cpu_s_ = 0;              // this thread's CPU time when the session began
  std::vector<Finished> finished_;        // reused, like done_, so that a message allocates less
  std::vector<EvaluationResult> done_;
};

}  // namespace

void serve_mpi_worker(int threads) {
  install_mujoco_handlers();
  Worker(threads).serve();
}

}  // namespace ruda
