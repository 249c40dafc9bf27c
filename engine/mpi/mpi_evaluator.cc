#include "engine/mpi/mpi_evaluator.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "engine/mpi/mpi_channel.h"
#include "engine/mpi/mpi_messages.h"
#include "engine/mpi/mpi_session.h"
#include "engine/util/elapsed.h"

namespace ruda {
namespace {

using Clock = std::chrono::steady_clock;

std::string rank_name(int rank, const std::string& host) {
  return "MPI rank " + std::to_string(rank) + (host.empty() ? "" : " on " + host);
}

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", s);
  return buf;
}

// sessions are numbered across the process's evaluators, so a worker's late answer to an
// earlier one is never taken for the current one's
std::uint64_t g_sessions = 0;

}  // namespace

MpiEvaluator::MpiEvaluator(const std::string& model_path, double timestep, double timeout_s)
    : channel_(std::make_unique<MpiChannel>()), timeout_s_(timeout_s), session_(++g_sessions) {
  const MpiWorld& world = mpi_world();
  if (!mpi_has_workers() || world.rank != 0) {
    throw std::logic_error("MpiEvaluator needs rank 0 of an MPI job with workers");
  }
  if (!(timeout_s > 0)) throw std::invalid_argument("the MPI timeout must be positive");

  // every worker loads the model and says how many threads it has
  SetupMessage setup;
  setup.session = session_;
  setup.model_path = std::filesystem::absolute(model_path).string();
  setup.model_hash = model_file_hash(setup.model_path);
  setup.timestep = timestep;
  const std::string bytes = encode_setup(setup);
  for (int w = 1; w < world.size; ++w) {
    channel_->send(w, kSetupTag, bytes);
    workers_.push_back({w, 0, "", 0, 0, Clock::now()});
  }
  const auto start = Clock::now();
  int ready = 0;
  while (ready < world.size - 1) {
    channel_->poll_sends();
    std::optional<IncomingMessage> m = channel_->receive();
    if (!m) {
      if (seconds_since(start) > timeout_s_) {
        for (const WorkerState& w : workers_) {
          if (w.threads == 0) {
            throw std::runtime_error(rank_name(w.rank, "") + " did not answer within " +
                                     seconds_text(timeout_s_) + " of being given the model");
          }
        }
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    const std::string source = rank_name(m->source, "");
    if (m->tag != kReadyTag && m->tag != kFailedTag) continue;  // a late word of a past session
    ReadyMessage r = decode_ready(m->bytes, source);
    if (r.session != session_) continue;
    WorkerState& w = workers_[static_cast<std::size_t>(m->source - 1)];
    w.host = r.host;
    if (m->tag == kFailedTag) throw std::runtime_error(rank_name(w.rank, w.host) + ": " + r.error);
    if (r.threads < 1) throw std::runtime_error(source + " reported no simulation threads");
    w.threads = r.threads;
    total_threads_ += r.threads;
    ++ready;
  }
  communicator_ = std::thread([this] { communicate(); });
}

MpiEvaluator::~MpiEvaluator() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  communicator_.join();
  // dropped mid-batch (an error): MPI may still read the buffers of unfinished sends, so they
  // are never freed; the job is then aborted (mpi_work_outstanding stays set)
  if (channel_->sends_in_flight() != 0) static_cast<void>(channel_.release());
}

void MpiEvaluator::submit(std::span<const Genome> genomes) {
  if (outstanding_ != 0) throw std::logic_error("submit() before the previous batch was drained");
  if (genomes.empty()) return;
  auto batch = std::make_shared<const std::vector<Genome>>(genomes.begin(), genomes.end());
  outstanding_ = batch->size();
  mpi_set_work_outstanding(true);
  {
    std::lock_guard lock(mutex_);
    batch_ = std::move(batch);
    ++batch_id_;
  }
  wake_.notify_all();
}

bool MpiEvaluator::next(EvaluationResult& result) {
  if (outstanding_ == 0) return false;
  for (;;) {
    if (std::optional<EvaluationResult> r = queue_.pop(std::chrono::milliseconds(50))) {
      result = std::move(*r);
      --outstanding_;
      return true;
    }
    if (failed_.load()) {
      std::lock_guard lock(mutex_);
      throw std::runtime_error(error_);
    }
  }
}

MpiTraffic MpiEvaluator::traffic() const {
  std::lock_guard lock(mutex_);
  return traffic_;
}

void MpiEvaluator::fail(std::string error) {
  {
    std::lock_guard lock(mutex_);
    error_ = std::move(error);
  }
  failed_.store(true);
}

void MpiEvaluator::communicate() {
  const double cpu_start = thread_cpu_seconds();
  try {
    std::unique_lock lock(mutex_);
    while (!stop_) {
      if (batch_id_ != current_id_) {
        current_ = batch_;
        current_id_ = batch_id_;
        next_unsent_ = received_ = 0;
      }
      lock.unlock();
      receive_results();
      top_up();
      channel_->poll_sends();
      check_timeouts();
      if (failed_.load()) return;
      lock.lock();
      traffic_.bytes_sent = channel_->bytes_sent();
      traffic_.bytes_received = channel_->bytes_received();
      traffic_.coordinator_busy_s = thread_cpu_seconds() - cpu_start;
      // MPI cannot wake a thread without spinning, so this one polls, as rarely as the work
      // allows: every waking costs ~10 us of CPU. while genomes remain to be sent, the queued
      // ones keep every worker busy for a whole episode, so 2 ms is soon enough; the batch's
      // last results are waited for closely; between batches a submit() wakes it
      const bool sending = current_ && next_unsent_ < current_->size();
      const bool finishing = current_ && !sending && received_ < current_->size();
      const auto wait = sending     ? std::chrono::microseconds(2000)
                        : finishing ? std::chrono::microseconds(250)
                                    : std::chrono::microseconds(50000);
      wake_.wait_for(lock, wait, [this] { return stop_ || batch_id_ != current_id_; });
    }
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

bool MpiEvaluator::receive_results() {
  bool any = false;
  while (std::optional<IncomingMessage> m = channel_->receive()) {
    any = true;
    WorkerState& w = workers_[static_cast<std::size_t>(m->source - 1)];
    if (m->tag != kResultsTag) {
      throw std::runtime_error(rank_name(w.rank, w.host) + " sent an unexpected message (tag " +
                               std::to_string(m->tag) + ")");
    }
    ResultsMessage r = decode_results(m->bytes, rank_name(w.rank, w.host));
    if (r.session != session_) continue;
    if (r.batch != current_id_ || static_cast<std::int64_t>(r.results.size()) > w.outstanding) {
      throw std::runtime_error(rank_name(w.rank, w.host) + " sent results it was not asked for");
    }
    w.outstanding -= static_cast<std::int64_t>(r.results.size());
    w.last_heard = Clock::now();
    received_ += r.results.size();
    {
      std::lock_guard lock(mutex_);
      traffic_.evaluations += static_cast<std::int64_t>(r.results.size());
      traffic_.worker_busy_s += r.busy_s - w.worker_busy_s;
    }
    w.worker_busy_s = r.busy_s;
    for (EvaluationResult& e : r.results) queue_.push(std::move(e));
    if (current_ && received_ == current_->size()) mpi_set_work_outstanding(false);
  }
  return any;
}

bool MpiEvaluator::top_up() {
  if (!current_ || next_unsent_ >= current_->size()) return false;
  bool any = false;
  const std::size_t n = workers_.size();
  for (std::size_t k = 0; k < n && next_unsent_ < current_->size(); ++k) {
    WorkerState& w = workers_[(next_worker_ + k) % n];
    // a genome queued behind each busy thread hides the round trip (one episode, ~10 ms, is
    // time enough for the refill); near the batch's end only idle threads get more, so that the
    // last genomes run side by side rather than queued behind one another
    const std::size_t unsent = current_->size() - next_unsent_;
    const std::int64_t queued = unsent > static_cast<std::size_t>(total_threads_) ? w.threads : 0;
    const std::int64_t room = w.threads + queued - w.outstanding;
    if (room <= 0) continue;
    const std::size_t count = std::min(static_cast<std::size_t>(room), unsent);
    std::span<const Genome> genomes(current_->data() + next_unsent_, count);
    channel_->send(
        w.rank, kChunkTag,
        encode_chunk(session_, current_id_, static_cast<std::int64_t>(next_unsent_), genomes));
    if (w.outstanding == 0) w.last_heard = Clock::now();  // its clock starts with the work
    w.outstanding += static_cast<std::int64_t>(count);
    next_unsent_ += count;
    any = true;
  }
  next_worker_ = (next_worker_ + 1) % n;
  return any;
}

void MpiEvaluator::check_timeouts() {
  for (const WorkerState& w : workers_) {
    if (w.outstanding > 0 && seconds_since(w.last_heard) > timeout_s_) {
      fail(rank_name(w.rank, w.host) + " holds " + std::to_string(w.outstanding) +
           " genome(s) and has sent nothing for " + seconds_text(timeout_s_) +
           ": it stopped answering (see --mpi-timeout)");
      return;
    }
  }
}

std::unique_ptr<Evaluator> make_mpi_evaluator(const std::string& model_path, double timeout_s) {
  return std::make_unique<MpiEvaluator>(model_path, 0, timeout_s);
}

std::optional<MpiTraffic> mpi_traffic(const Evaluator& evaluator) {
  const auto* mpi = dynamic_cast<const MpiEvaluator*>(&evaluator);
  if (!mpi) return std::nullopt;
  return mpi->traffic();
}

}  // namespace ruda
