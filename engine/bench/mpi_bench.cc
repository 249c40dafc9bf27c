// ruda bench --mpi: evaluations/s through the local evaluator and through MPI with 1, 2, 3 ...
// ranks on the same cores, side by side, and what the MPI path costs per evaluation.
//
// Each measurement is its own process (`ruda bench --mpi-round`, under mpirun or not), and the
// configurations alternate round by round, so a busy machine slows them alike; rates are medians.
#include "engine/bench/mpi_bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/bench/throughput.h"
#include "engine/mpi/make_evaluator.h"
#include "engine/mpi/mpi_session.h"
#include "engine/random_genomes.h"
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

}  // namespace

int run_mpi_bench_round(const MpiBenchOptions& o, const mjModel* m) {
  std::unique_ptr<Evaluator> evaluator = make_evaluator(m, o.model, o.threads);
  evaluator->evaluate(random_genomes(o.seed, kBatch));  // warm-up
  const std::optional<MpiTraffic> before = mpi_traffic(*evaluator);
  const auto start = std::chrono::steady_clock::now();
  long evaluations = 0;
  for (std::uint64_t b = 1; b < 3 || seconds_since(start) < o.seconds; ++b) {
    evaluations +=
        static_cast<long>(evaluator->evaluate(random_genomes(o.seed + b, kBatch)).size());
  }
  const double wall = seconds_since(start);
  nlohmann::json j = {{"ranks", mpi_world().size},  {"threads", evaluator->concurrency()},
                      {"evaluations", evaluations}, {"evals_per_s", evaluations / wall},
                      {"bytes_per_eval", 0.0},      {"coordinator_us_per_eval", 0.0},
                      {"worker_us_per_eval", 0.0}};
  if (before) {
    const MpiTraffic after = *mpi_traffic(*evaluator);
    const double n = static_cast<double>(after.evaluations - before->evaluations);
    j["bytes_per_eval"] = static_cast<double>(after.bytes_sent + after.bytes_received -
                                              before->bytes_sent - before->bytes_received) /
                          n;
    j["coordinator_us_per_eval"] =
        1e6 * (after.coordinator_busy_s - before->coordinator_busy_s) / n;
    j["worker_us_per_eval"] = 1e6 * (after.worker_busy_s - before->worker_busy_s) / n;
  }
  std::cout << j.dump() << std::endl;
  return 0;
}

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
                                     std::to_string(o.seconds), "--seed", std::to_string(o.seed)});
      c.rounds.push_back(run_round(command));
      progress.update(++done);
    }
  }

  // each round's rate over the local one measured just before it: a paired ratio, which the
  // machine's slower and faster moments affect far less than a ratio of medians
  nlohmann::json rows = nlohmann::json::array();
  for (const Configuration& c : configs) {
    std::vector<double> ratios;
    for (int r = 0; r < o.rounds; ++r) {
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
                    {"worker_us_per_eval", median_of(c.rounds, "worker_us_per_eval")}});
  }
  if (o.json) {
    std::cout << nlohmann::json{{"cores", cores}, {"rounds", o.rounds}, {"rows", rows}}.dump(2)
              << "\n";
    return 0;
  }
  std::printf(
      "evaluations through each path on %d simulating cores, batches of %zu, medians of %d "
      "alternating rounds of %g s; vs local: the median of each round's ratio to the local "
      "rate of the same round; us/eval: CPU time of the communicating threads\n\n",
      cores, kBatch, o.rounds, o.seconds);
  std::printf(
      "| configuration | simulating | evals/s | vs local (range) | bytes/eval | rank 0 us/eval | "
      "worker us/eval |\n|---|---|---|---|---|---|---|\n");
  for (const auto& r : rows) {
    std::printf("| %s | %s | %.1f | %.3f (%.3f-%.3f) | %.0f | %.1f | %.1f |\n",
                r["configuration"].get<std::string>().c_str(),
                r["simulating"].get<std::string>().c_str(), r["evals_per_s"].get<double>(),
                r["ratio_to_local"].get<double>(), r["ratio_to_local_min"].get<double>(),
                r["ratio_to_local_max"].get<double>(), r["bytes_per_eval"].get<double>(),
                r["coordinator_us_per_eval"].get<double>(), r["worker_us_per_eval"].get<double>());
  }
  return 0;
}

}  // namespace ruda
