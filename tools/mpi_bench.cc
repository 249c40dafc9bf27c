// ruda bench --mpi: evaluations/s through the local evaluator and through MPI with 1, 2, 3 ...
// ranks on the same cores, side by side, and what the MPI path costs per evaluation.
//
// Each measurement is its own process (`ruda bench --mpi-round`, under mpirun or not), and the
// configurations alternate round by round, so a busy machine slows them alike; rates are medians.
#include "tools/mpi_bench.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "engine/make_evaluator.h"
#include "engine/mpi_session.h"
#include "engine/random_genomes.h"
#include "engine/throughput.h"
#ifdef RUDA_HAVE_MPI
#include "engine/mpi_evaluator.h"
#endif
#include "tools/progress.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kBatch = 128;  // a run's batch (RunConfig::batch_size)

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// a program on PATH, or "" when there is none
std::string find_on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path candidate = fs::path(dirs.substr(start, end - start)) / name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate.string();
    start = end + 1;
  }
  return "";
}

struct Configuration {
  std::string label, simulating;
  int ranks = 0;  // 0: no MPI
  int threads = 0;
  std::vector<nlohmann::json> rounds;
};

nlohmann::json run_round(const std::string& command) {
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) throw std::runtime_error("cannot run " + command);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  if (pclose(pipe) != 0) throw std::runtime_error("this failed: " + command);
  const std::size_t line = out.rfind('{');
  if (line == std::string::npos) throw std::runtime_error("no measurement from " + command);
  return nlohmann::json::parse(out.substr(line));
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
#ifdef RUDA_HAVE_MPI
  auto* mpi = dynamic_cast<MpiEvaluator*>(evaluator.get());
  const MpiTraffic before = mpi ? mpi->traffic() : MpiTraffic{};
#endif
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
#ifdef RUDA_HAVE_MPI
  if (mpi) {
    const MpiTraffic after = mpi->traffic();
    const double n = static_cast<double>(after.evaluations - before.evaluations);
    j["bytes_per_eval"] = static_cast<double>(after.bytes_sent + after.bytes_received -
                                              before.bytes_sent - before.bytes_received) /
                          n;
    j["coordinator_us_per_eval"] = 1e6 * (after.coordinator_busy_s - before.coordinator_busy_s) / n;
    j["worker_us_per_eval"] = 1e6 * (after.worker_busy_s - before.worker_busy_s) / n;
  }
#endif
  std::cout << j.dump() << std::endl;
  return 0;
}

int run_mpi_bench(const MpiBenchOptions& o) {
  if (!mpi_built()) throw std::runtime_error("this ruda was built without MPI");
  const std::string mpirun = find_on_path("mpirun");
  if (mpirun.empty()) throw std::runtime_error("mpirun not found on PATH (install openmpi-bin)");
  const int cores =
      o.threads > 0 ? o.threads : static_cast<int>(std::thread::hardware_concurrency());
  const std::string self = fs::read_symlink("/proc/self/exe").string();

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
      std::string command;
      if (c.ranks > 0) {
        command = quoted(mpirun) + " -np " + std::to_string(c.ranks) +
                  " --oversubscribe --bind-to none" +
                  (geteuid() == 0 ? " --allow-run-as-root" : "") + " ";
      }
      command += quoted(self) + " bench --mpi-round --model " + quoted(o.model) + " --threads " +
                 std::to_string(c.threads) + " --seconds " + std::to_string(o.seconds) +
                 " --seed " + std::to_string(o.seed) + " 2>&1";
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
