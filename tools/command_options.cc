#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/dart/dart_backend.h"
#include "engine/genome_file.h"
#include "engine/mpi/mpi_session.h"
#include "engine/mujoco_model.h"
#include "engine/random_genomes.h"
#include "engine/util/number_format.h"
#include "tasks/run/archive_folder.h"
#include "tasks/run/elite_selection.h"
#include "tasks/run/run_config.h"
#include "tools/commands.h"

namespace ruda {

void add_model_option(CLI::App* sub, std::string& path) {
  path = default_model_path();
  sub->add_option("--model", path, "MJCF model of the hexapod")->capture_default_str();
}

void add_threads_option(CLI::App* sub, int& threads) {
  threads = 0;
  sub->add_option("--threads", threads, "simulation threads (0: one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
}

namespace {

// a CLI check from a function that throws std::invalid_argument naming what is wrong
CLI::Validator check_of(void (*check)(const std::string&), const std::string& choices) {
  return CLI::Validator(
      [check](std::string& text) -> std::string {
        try {
          check(text);
        } catch (const std::invalid_argument& e) {
          return e.what();
        }
        return "";
      },
      choices);
}

}  // namespace

CLI::Validator dart_collision_check() {
  return check_of(check_dart_collision, "bullet|ode|fcl|dart");
}

CLI::Validator dart_floor_check() { return check_of(check_dart_floor, "box|plane"); }

CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [at, error] = std::from_chars(text.data(), end, value);
        if (text.empty() || error != std::errc() || at != end) {
          return "a seed is an integer in [0, 18446744073709551615], got '" + text + "'";
        }
        return "";
      },
      "SEED");
}

void check_batch_fits(long long n, std::size_t bytes_each, const std::string& option) {
  const double need = static_cast<double>(n) * static_cast<double>(bytes_each);
  const double memory =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  if (memory > 0 && need > memory / 2) {
    throw std::invalid_argument(option + " " + std::to_string(n) + " needs about " +
                                format_number(need / 1e9, 3) + " GB, more than half of this " +
                                "machine's " + format_number(memory / 1e9, 3) +
                                " GB: split it into smaller batches");
  }
}

}  // namespace ruda

namespace ruda {

void add_mpi_timeout_option(CLI::App* sub) {
  sub->add_option_function<double>(
      "--mpi-timeout",
      [](const double& s) {
        if (!(s > 0) || !std::isfinite(s)) {
          throw CLI::ValidationError("--mpi-timeout", "must be a positive number of seconds");
        }
        mpi_set_timeout(s);
      },
      "under MPI: seconds a worker holding genomes may stay silent before the job ends "
      "(default 120)");
}

Controllers load_controllers(const std::string& run, const std::string& select,
                             const std::string& genome_file, long long random, std::uint64_t seed,
                             const std::string& model) {
  Controllers c;
  c.model = model;
  if (!run.empty()) {
    RunConfig config;
    read_run_config_file(run + "/config.json", config);
    const ArchiveRecords archive = read_archive_folder(run);
    for (std::size_t row :
         select_elites(parse_elite_selection(select), archive, config.task_kind(), seed)) {
      c.genomes.push_back(archive.elites[row].genome);
    }
    c.source = "elites " + select + " of " + run;
    c.model = config.model.empty() ? default_model_path() : config.model;
  } else if (!genome_file.empty()) {
    c.genomes = read_genome_file(genome_file);
    c.source = genome_file;
  } else {
    c.genomes = random_genomes(seed, static_cast<std::size_t>(random));
    c.source = std::to_string(random) + " random controllers, seed " + std::to_string(seed);
  }
  return c;
}

}  // namespace ruda
