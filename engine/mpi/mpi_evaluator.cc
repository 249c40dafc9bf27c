#include "engine/mpi/mpi_evaluator.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <stdexcept>

#include "engine/mpi/mpi_channel.h"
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

std::chrono::microseconds microseconds(double s) {
  return std::chrono::microseconds(std::llround(1e6 * s));
}

// sessions are numbered across the process's evaluators, so a worker's late answer to an
// earlier one is never taken for the current one's
std::uint64_t g_sessions = 0;

// MPI cannot wake a thread without spinning, so the communication thread polls, and every
// waking costs rank 0 ~10-40 us of CPU (its own and the caller's; the more on a busy or virtual
// machine): the bounds of its pace
constexpr double kMinPoll = 0.005, kMaxPoll = 0.025;
constexpr double kMinFinishing = 0.00025;
constexpr double kIdlePoll = 0.05;  // between batches, when a submit() wakes it anyway
// a message's results, when the evaluations are short enough to gather so many (each message
// costs rank 0 ~10-20 us, a result ~2 us); at most this many genomes queued per worker thread
constexpr double kResultsPerMessage = 8;
constexpr std::int64_t kMaxQueuedPerThread = 64;

}  // namespace

// how the work is paced, from the shortest evaluation time E measured on any worker: while
// genomes remain to be sent rank 0 looks every E/4 (within [kMinPoll, kMaxPoll]), and workers
// gather their results at least as long (hold_time), so that a waking and a message serve
// many evaluations (see wait_time for the batch's end)
struct MpiEvaluator::Pace {
  double evaluation_s = 0;  // E; 0 until measured
  double poll_s = kMinPoll;
};

MpiEvaluator::MpiEvaluator(const std::string& model_path, double timestep, double timeout_s,
                           double episode_seconds)
    : channel_(std::make_unique<MpiChannel>()),
      message_(std::make_unique<IncomingMessage>()),
      timeout_s_(timeout_s),
      session_(++g_sessions) {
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
  setup.episode_seconds = episode_seconds;
  const std::string bytes = encode_setup(setup);
  for (int w = 1; w < world.size; ++w) {
    channel_->send(w, kSetupTag, bytes);
    workers_.push_back({w, 0, rank_name(w, ""), 0, 0, 0, Clock::now()});
  }
  wait_until_ready();
  communicator_ = std::thread([this] { communicate(); });
}

void MpiEvaluator::wait_until_ready() {
  const auto start = Clock::now();
  int ready = 0;
  IncomingMessage& m = *message_;
  while (ready < static_cast<int>(workers_.size())) {
    channel_->poll_sends();
    if (!channel_->receive(m)) {
      if (seconds_since(start) > timeout_s_) {
        for (const WorkerState& w : workers_) {
          if (w.threads == 0) {
            throw std::runtime_error(w.name + " did not answer within " + seconds_text(timeout_s_) +
                                     " of being given the model");
          }
        }
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      continue;
    }
    const std::string source = rank_name(m.source, "");
    if (m.tag != kReadyTag && m.tag != kFailedTag) continue;  // a late word of a past session
    ReadyMessage r = decode_ready(m.bytes, source);
    if (r.session != session_) continue;
    WorkerState& w = workers_[static_cast<std::size_t>(m.source - 1)];
    w.name = rank_name(w.rank, r.host);
    if (m.tag == kFailedTag) throw std::runtime_error(w.name + ": " + r.error);
    if (r.threads < 1) throw std::runtime_error(source + " reported no simulation threads");
    w.threads = r.threads;
    total_threads_ += r.threads;
    ++ready;
  }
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
  if (next_taken_ == taken_.size()) take_arrived();
  result = std::move(taken_[next_taken_++]);
  --outstanding_;
  return true;
}

// waits for results (one waking per message's worth, not per result) and takes them all
void MpiEvaluator::take_arrived() {
  taken_.clear();
  next_taken_ = 0;
  std::unique_lock lock(mutex_);
  ready_.wait(lock, [this] { return !arrived_.empty() || failed_; });
  if (arrived_.empty()) throw std::runtime_error(error_);
  std::swap(taken_, arrived_);  // arrived_ keeps taken_'s capacity for the next ones
}

MpiTraffic MpiEvaluator::traffic() const {
  std::lock_guard lock(mutex_);
  return traffic_;
}

void MpiEvaluator::fail(std::string error) {
  {
    std::lock_guard lock(mutex_);
    error_ = std::move(error);
    failed_ = true;
  }
  ready_.notify_all();
}

void MpiEvaluator::communicate() {
  cpu_start_ = thread_cpu_seconds();
  try {
    std::unique_lock lock(mutex_);
    while (!stop_) {
      if (batch_id_ != current_id_) take_batch();
      lock.unlock();
      ++incoming_wakes_;
      const Pace p = pace();
      receive_results();
      top_up(p);
      channel_->poll_sends();
      check_timeouts();
      lock.lock();
      if (failed_) return;
      if (publish()) {
        // woken outside the lock, which the caller would otherwise wait for at once
        lock.unlock();
        ready_.notify_one();
        lock.lock();
      }
      wake_.wait_for(lock, wait_time(p), [this] { return stop_ || batch_id_ != current_id_; });
    }
  } catch (const std::exception& e) {
    fail(e.what());
  }
}

void MpiEvaluator::take_batch() {
  current_ = batch_;
  current_id_ = batch_id_;
  next_unsent_ = received_ = 0;
}

MpiEvaluator::Pace MpiEvaluator::pace() const {
  double e = 0;
  for (const WorkerState& w : workers_) {
    if (w.evaluation_s > 0 && (e == 0 || w.evaluation_s < e)) e = w.evaluation_s;
  }
  Pace p;
  if (e == 0) return p;  // none measured yet
  p.evaluation_s = e;
  p.poll_s = std::clamp(e / 4, kMinPoll, kMaxPoll);
  return p;
}

std::chrono::microseconds MpiEvaluator::wait_time(const Pace& p) const {
  if (!current_ || received_ == current_->size()) return microseconds(kIdlePoll);
  if (next_unsent_ < current_->size()) return microseconds(p.poll_s);
  // every genome sent: the caller waits for the last results, due in about E x (results
  // missing / threads), so rank 0 sleeps half of that, nearer and nearer the end (workers send
  // at once once their genomes run out)
  const double rounds_left =
      static_cast<double>(current_->size() - received_) / static_cast<double>(total_threads_);
  return microseconds(std::clamp(0.5 * p.evaluation_s * rounds_left, kMinFinishing, p.poll_s));
}

// hands what has arrived to the caller, under mutex_, for one waking of the caller (true) for
// all of it
bool MpiEvaluator::publish() {
  if (incoming_evaluations_ == 0) return false;
  std::vector<EvaluationResult>& results = incoming_.results;
  if (arrived_.empty()) {
    std::swap(arrived_, results);
  } else {
    std::move(results.begin(), results.end(), std::back_inserter(arrived_));
  }
  results.clear();
  traffic_.evaluations += incoming_evaluations_;
  traffic_.worker_busy_s += incoming_worker_busy_s_;
  traffic_.bytes_sent = channel_->bytes_sent();
  traffic_.bytes_received = channel_->bytes_received();
  traffic_.coordinator_busy_s = thread_cpu_seconds() - cpu_start_;
  traffic_.coordinator_wakes += incoming_wakes_;
  traffic_.result_messages += incoming_messages_;
  incoming_evaluations_ = incoming_wakes_ = incoming_messages_ = 0;
  incoming_worker_busy_s_ = 0;
  return true;
}

void MpiEvaluator::receive_results() {
  while (channel_->receive(*message_)) receive(*message_);
  if (current_ && received_ == current_->size()) mpi_set_work_outstanding(false);
}

void MpiEvaluator::receive(const IncomingMessage& m) {
  WorkerState& w = workers_[static_cast<std::size_t>(m.source - 1)];
  if (m.tag != kResultsTag) {
    throw std::runtime_error(w.name + " sent an unexpected message (tag " + std::to_string(m.tag) +
                             ")");
  }
  const std::size_t before = incoming_.results.size();
  decode_results_into(m.bytes, w.name, incoming_);
  const auto n = static_cast<std::int64_t>(incoming_.results.size() - before);
  if (incoming_.session != session_) {  // a late word of a past session
    incoming_.results.resize(before);
    return;
  }
  if (incoming_.batch != current_id_ || n > w.outstanding) {
    throw std::runtime_error(w.name + " sent results it was not asked for");
  }
  w.outstanding -= n;
  ++incoming_messages_;
  w.last_heard = Clock::now();
  received_ += static_cast<std::size_t>(n);
  incoming_evaluations_ += n;
  incoming_worker_busy_s_ += incoming_.busy_s - w.worker_busy_s;
  w.worker_busy_s = incoming_.busy_s;
  if (n > 0 && incoming_.evaluation_s > 0) {
    const double mean = incoming_.evaluation_s / static_cast<double>(n);
    w.evaluation_s = w.evaluation_s == 0 ? mean : 0.75 * w.evaluation_s + 0.25 * mean;
  }
}

// how long a worker gathers results into one message: about kResultsPerMessage of them, within
// one to four of rank 0's looks; just one look when even four would not gather two results
double MpiEvaluator::hold_time(const WorkerState& w, const Pace& p) {
  if (w.evaluation_s <= 0) return p.poll_s;
  const double gap = w.evaluation_s / w.threads;  // between its results
  const double hold = std::clamp(kResultsPerMessage * gap, p.poll_s, 4 * p.poll_s);
  return hold < 2 * gap ? p.poll_s : hold;
}

// genomes queued behind a worker's busy threads: enough to last while a result comes back and
// the refill goes out (the worker's hold, rank 0's look, the worker's next look), half as much
// again to spare; one a thread (and so at least) until its evaluations are measured
std::int64_t MpiEvaluator::queue_depth(const WorkerState& w, const Pace& p, double hold_s) {
  if (w.evaluation_s <= 0) return w.threads;
  const double lasting = 1.5 * (p.poll_s + 2 * hold_s) / w.evaluation_s;
  return std::clamp<std::int64_t>(std::llround(w.threads * lasting), w.threads,
                                  kMaxQueuedPerThread * w.threads);
}

void MpiEvaluator::top_up(const Pace& p) {
  if (!current_ || next_unsent_ >= current_->size()) return;
  const std::size_t n = workers_.size();
  for (std::size_t k = 0; k < n && next_unsent_ < current_->size(); ++k) {
    WorkerState& w = workers_[(next_worker_ + k) % n];
    // near the batch's end only idle threads get more, so that the last genomes run side by
    // side rather than queued behind one another
    const std::size_t unsent = current_->size() - next_unsent_;
    const double hold_s = hold_time(w, p);
    const std::int64_t queued =
        unsent > static_cast<std::size_t>(total_threads_) ? queue_depth(w, p, hold_s) : 0;
    const std::int64_t room = w.threads + queued - w.outstanding;
    if (room <= 0) continue;
    const std::size_t count = std::min(static_cast<std::size_t>(room), unsent);
    std::span<const Genome> genomes(current_->data() + next_unsent_, count);
    channel_->send(w.rank, kChunkTag,
                   encode_chunk(session_, current_id_, static_cast<std::int64_t>(next_unsent_),
                                hold_s, genomes));
    if (w.outstanding == 0) w.last_heard = Clock::now();  // its clock starts with the work
    w.outstanding += static_cast<std::int64_t>(count);
    next_unsent_ += count;
  }
  next_worker_ = (next_worker_ + 1) % n;
}

void MpiEvaluator::check_timeouts() {
  for (const WorkerState& w : workers_) {
    if (w.outstanding > 0 && seconds_since(w.last_heard) > timeout_s_) {
      fail(w.name + " holds " + std::to_string(w.outstanding) +
           " genome(s) and has sent nothing for " + seconds_text(timeout_s_) +
           ": it stopped answering (see --mpi-timeout)");
      return;
    }
  }
}

std::unique_ptr<Evaluator> make_mpi_evaluator(const std::string& model_path, double timeout_s,
                                              double episode_seconds) {
  return std::make_unique<MpiEvaluator>(model_path, 0, timeout_s, episode_seconds);
}

std::optional<MpiTraffic> mpi_traffic(const Evaluator& evaluator) {
  const auto* mpi = dynamic_cast<const MpiEvaluator*>(&evaluator);
  if (!mpi) return std::nullopt;
  return mpi->traffic();
}

}  // namespace ruda
