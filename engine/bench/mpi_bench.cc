// ruda bench --mpi: evaluations/s through the local evaluator and through MPI with 1, 2, 3 ...
// ranks on the same cores, side by side, and what the MPI path costs per evaluation.
//
// Each measurement is its own process (`ruda bench --mpi-round`, under mpirun or not), and the
// configurations alternate round by round, so a busy machine slows them alike; rates are medians.
#include "engine/bench/mpi_bench.h"

#include <omp.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/bench/throughput.h"
#include "engine/episode.h"
#include "engine/mpi/make_evaluator.h"
#include "engine/mpi/mpi_messages.h"
#include "engine/mpi/mpi_session.h"
#include "engine/mujoco_model.h"
#include "engine/random_genomes.h"
#include "engine/util/binary_io.h"
#include "engine/util/child_process.h"
#include "engine/util/elapsed.h"
#include "engine/util/progress.h"
#include "engine/util/quantiles.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kBatch = 128;  // a run's batch (RunConfig::batch_size)

struct Configuration {
  std::string label, simulating;
  int ranks = 0;  // 0: no MPI
  int threads = 0;
  std::vector<nlohmann::json> rounds;
};

// one measurement, in a process of its own; its stderr joins its stdout, shown when it fails
nlohmann::json run_round(const std::vector<std::string>& command) {
  std::string text;
  for (const auto& a : command) text += (text.empty() ? "" : " ") + a;
  const ChildOutput round = run_capturing(command, ChildStream::kPipe);
  if (round.status != 0) throw std::runtime_error("this failed: " + text + "\n" + round.out);
  const std::size_t line = round.out.rfind('{');
  if (line == std::string::npos) throw std::runtime_error("no measurement from " + text);
  return nlohmann::json::parse(round.out.substr(line));
}

double median_of(const std::vector<nlohmann::json>& rounds, const char* key) {
  std::vector<double> v;
  for (const auto& r : rounds) v.push_back(r.at(key).get<double>());
  return median(v);
}

double cpu_seconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// the local reference for shortened episodes: BatchEvaluator's work (one mjData per OpenMP
// thread, a dynamic schedule over the batch) on the shortened plan, which it does not take
class ShortEpisodeEvaluator : public Evaluator {
 public:
  ShortEpisodeEvaluator(const mjModel* m, int threads, double seconds)
      : model_(m),
        plan_(make_episode_plan(m)),
        threads_(threads > 0 ? threads : omp_get_max_threads()) {
    shorten_episodes(plan_, seconds);
    install_mujoco_handlers();
    for (int t = 0; t < threads_; ++t) data_.push_back(make_data(m));
  }

  void submit(std::span<const Genome> genomes) override {
    results_.assign(genomes.size(), {});
    next_ = 0;
    const long n = static_cast<long>(genomes.size());
#pragma omp parallel for num_threads(threads_) schedule(dynamic, 1)
    for (long i = 0; i < n; ++i) {
      results_[i] = run_episode(model_, plan_, data_[omp_get_thread_num()].get(), genomes[i], i);
    }
  }
  bool next(EvaluationResult& result) override {
    if (next_ == results_.size()) return false;
    result = std::move(results_[next_++]);
    return true;
  }
  int concurrency() const override { return threads_; }

 private:
  const mjModel* model_;
  EpisodePlan plan_;
  int threads_;
  std::vector<DataPtr> data_;
  std::vector<EvaluationResult> results_;
  std::size_t next_ = 0;
};

// the results of the first batches, which every round evaluates alike, as one number: MPI must
// give the local evaluator's results bit for bit, whatever its pace
constexpr std::uint64_t kHashedBatches = 3;
std::uint64_t hash_results(std::uint64_t hash, const std::vector<EvaluationResult>& results) {
  const std::string bytes = encode_results(0, 0, 0, 0, results);
  return mix_seed(hash ^ fnv1a(bytes.data(), bytes.size()));
}

std::unique_ptr<Evaluator> bench_evaluator(const MpiBenchOptions& o, const mjModel* m) {
  if (o.episode_seconds >= kEpisodeSeconds) return make_evaluator(m, o.model, o.threads);
  if (mpi_has_workers()) return make_mpi_evaluator(o.model, mpi_timeout(), o.episode_seconds);
  return std::make_unique<ShortEpisodeEvaluator>(m, o.threads, o.episode_seconds);
}

// what the MPI path cost per evaluation between two readings of its traffic
void add_mpi_costs(nlohmann::json& j, const MpiTraffic& before, const MpiTraffic& after,
                   double caller_cpu_s, double process_cpu_s) {
  const double n = static_cast<double>(after.evaluations - before.evaluations);
  j["caller_us_per_eval"] = 1e6 * caller_cpu_s / n;
  j["rank0_us_per_evaluation"] = 1e6 * process_cpu_s / n;
  j["bytes_per_eval"] = static_cast<double>(after.bytes_sent + after.bytes_received -
                                            before.bytes_sent - before.bytes_received) /
                        n;
  j["coordinator_us_per_eval"] = 1e6 * (after.coordinator_busy_s - before.coordinator_busy_s) / n;
  j["worker_us_per_eval"] = 1e6 * (after.worker_busy_s - before.worker_busy_s) / n;
  j["wakes_per_eval"] = static_cast<double>(after.coordinator_wakes - before.coordinator_wakes) / n;
  const auto messages = std::max<std::int64_t>(1, after.result_messages - before.result_messages);
  j["results_per_message"] = n / static_cast<double>(messages);
}

}  // namespace

int run_mpi_bench_round(const MpiBenchOptions& o, const mjModel* m) {
  std::unique_ptr<Evaluator> evaluator = bench_evaluator(o, m);
  std::uint64_t hash = hash_results(0, evaluator->evaluate(random_genomes(o.seed, kBatch)));
  const std::optional<MpiTraffic> before = mpi_traffic(*evaluator);
  // rank 0's CPU: the whole process (the communication thread, the caller's submit() and
  // next(), MPI's own threads), less the caller's own work: making genomes, hashing results
  const double process_start = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID);
  const double caller_start = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
  double own_cpu = 0;
  const auto start = std::chrono::steady_clock::now();
  long evaluations = 0;
  for (std::uint64_t b = 1; b < kHashedBatches || seconds_since(start) < o.seconds; ++b) {
    double t = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
    const std::vector<Genome> genomes = random_genomes(o.seed + b, kBatch);
    own_cpu += cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - t;
    const std::vector<EvaluationResult> results = evaluator->evaluate(genomes);
    evaluations += static_cast<long>(results.size());
    t = cpu_seconds(CLOCK_THREAD_CPUTIME_ID);
    if (b < kHashedBatches) hash = hash_results(hash, results);
    own_cpu += cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - t;
  }
  const double wall = seconds_since(start);
  const double process_cpu = cpu_seconds(CLOCK_PROCESS_CPUTIME_ID) - process_start - own_cpu;
  const double caller_cpu = cpu_seconds(CLOCK_THREAD_CPUTIME_ID) - caller_start - own_cpu;
  nlohmann::json j = {{"ranks", mpi_world().size},  {"threads", evaluator->concurrency()},
                      {"evaluations", evaluations}, {"evals_per_s", evaluations / wall},
                      {"bytes_per_eval", 0.0},      {"coordinator_us_per_eval", 0.0},
                      {"caller_us_per_eval", 0.0},  {"rank0_us_per_evaluation", 0.0},
                      {"worker_us_per_eval", 0.0},  {"wakes_per_eval", 0.0},
                      {"results_per_message", 0.0}, {"results_hash", hash}};
  if (before) {
    add_mpi_costs(j, *before, *mpi_traffic(*evaluator), caller_cpu, process_cpu);
  }
  std::cout << j.dump() << std::endl;
  return 0;
}

namespace {

void print_table(const MpiBenchOptions& o, int cores, const nlohmann::json& rows) {
  std::printf(
      "evaluations through each path on %d simulating cores, batches of %zu, episodes of %g s, "
      "medians of %d alternating rounds of %g s; vs local: the median of each round's ratio to "
      "the local rate of the same round; us/eval: CPU time per evaluation of rank 0's "
      "communication thread (comm), of its caller's submit() and next() (caller), of its whole "
      "process less the caller's own work (rank 0), and of the workers' communicating threads; "
      "ceiling: the evaluations/s at which rank 0 would fill a core (1e6 / rank 0 us); same: "
      "the first %llu batches' results bit for bit the local evaluator's\n\n",
      cores, kBatch, o.episode_seconds, o.rounds, o.seconds,
      static_cast<unsigned long long>(kHashedBatches));
  std::printf(
      "| configuration | simulating | evals/s | vs local (range) | bytes/eval | comm us/eval | "
      "caller us/eval | rank 0 us/eval | rank 0 ceiling evals/s | worker us/eval | same |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows) {
    std::printf(
        "| %s | %s | %.1f | %.3f (%.3f-%.3f) | %.0f | %.1f | %.1f | %.1f | %.0f | %.1f | %s |\n",
        r["configuration"].get<std::string>().c_str(), r["simulating"].get<std::string>().c_str(),
        r["evals_per_s"].get<double>(), r["ratio_to_local"].get<double>(),
        r["ratio_to_local_min"].get<double>(), r["ratio_to_local_max"].get<double>(),
        r["bytes_per_eval"].get<double>(), r["coordinator_us_per_eval"].get<double>(),
        r["caller_us_per_eval"].get<double>(), r["rank0_us_per_evaluation"].get<double>(),
        r["rank0_ceiling_evals_per_s"].get<double>(), r["worker_us_per_eval"].get<double>(),
        r["identical_to_local"].get<bool>() ? "yes" : "NO");
  }
}
}  // namespace

int run_mpi_bench(const MpiBenchOptions& o) {
  if (!mpi_built()) throw std::runtime_error(std::string("bench --mpi: ") + kMpiMissing);
  const std::string mpirun = find_on_path("mpirun");
  if (mpirun.empty()) throw std::runtime_error("mpirun not found on PATH (install openmpi-bin)");
  const int cores =
      o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  const std::string self = self_executable();

  // every configuration simulates on `cores` threads in all; rank 0 simulates only alone
  std::vector<Configuration> configs;
  configs.push_back({"local (no MPI)", std::to_string(cores) + " threads", 0, cores, {}});
  for (int r : o.ranks) {
    const int per_worker = r == 1 ? cores : std::max(1, cores / (r - 1));
    const std::string simulating =
        r == 1 ? "rank 0: " + std::to_string(cores) + " threads"
               : std::to_string(r - 1) + " worker(s) x " + std::to_string(per_worker) + " threads";
    configs.push_back({"mpirun -np " + std::to_string(r), simulating, r, per_worker, {}});
  }

  Progress progress("mpi bench", static_cast<double>(o.rounds * configs.size()), "runs");
  int done = 0;
  for (int round = 0; round < o.rounds; ++round) {
    for (Configuration& c : configs) {
      std::vector<std::string> command;
      if (c.ranks > 0) {
        command = {mpirun, "-np", std::to_string(c.ranks), "--oversubscribe", "--bind-to", "none"};
        if (geteuid() == 0) command.push_back("--allow-run-as-root");
      }
      command.insert(command.end(), {self, "bench", "--mpi-round", "--model", o.model, "--threads",
                                     std::to_string(c.threads), "--seconds",
                                     std::to_string(o.seconds), "--seed", std::to_string(o.seed),
                                     "--episode-seconds", std::to_string(o.episode_seconds)});
      c.rounds.push_back(run_round(command));
      progress.update(++done);
    }
  }

  // each round's rate over the local one measured just before it: a paired ratio, which the
  // machine's slower and faster moments affect far less than a ratio of medians
  nlohmann::json rows = nlohmann::json::array();
  for (const Configuration& c : configs) {
    const double rank0_us = median_of(c.rounds, "rank0_us_per_evaluation");
    std::vector<double> ratios;
    bool identical = true;
    for (int r = 0; r < o.rounds; ++r) {
      identical =
          identical && c.rounds[r].at("results_hash") == configs[0].rounds[r].at("results_hash");
      ratios.push_back(c.rounds[r].at("evals_per_s").get<double>() /
                       configs[0].rounds[r].at("evals_per_s").get<double>());
    }
    rows.push_back({{"configuration", c.label},
                    {"ranks", c.ranks},
                    {"simulating", c.simulating},
                    {"evals_per_s", median_of(c.rounds, "evals_per_s")},
                    {"ratio_to_local", median(ratios)},
                    {"ratio_to_local_min", *std::min_element(ratios.begin(), ratios.end())},
                    {"ratio_to_local_max", *std::max_element(ratios.begin(), ratios.end())},
                    {"bytes_per_eval", median_of(c.rounds, "bytes_per_eval")},
                    {"coordinator_us_per_eval", median_of(c.rounds, "coordinator_us_per_eval")},
                    {"caller_us_per_eval", median_of(c.rounds, "caller_us_per_eval")},
                    {"rank0_us_per_evaluation", rank0_us},
                    {"rank0_ceiling_evals_per_s", rank0_us > 0 ? 1e6 / rank0_us : 0.0},
                    {"identical_to_local", identical},
                    {"worker_us_per_eval", median_of(c.rounds, "worker_us_per_eval")},
                    {"wakes_per_eval", median_of(c.rounds, "wakes_per_eval")},
                    {"results_per_message", median_of(c.rounds, "results_per_message")}});
  }
  if (o.json) {
    std::cout << nlohmann::json{{"cores", cores},
                                {"rounds", o.rounds},
                                {"episode_seconds", o.episode_seconds},
                                {"rows", rows}}
                     .dump(2)
              << "\n";
    return 0;
  }
  print_table(o, cores, rows);
  return 0;
}

}  // namespace ruda
