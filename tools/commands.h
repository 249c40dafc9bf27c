// The CLI's subcommands: each registers its options on the app and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/util/genome.h"

namespace ruda {

// a registered subcommand's action, run after parsing; returns the exit code
using CommandAction = std::function<int()>;

CommandAction add_eval_command(CLI::App& app);
CommandAction add_bench_command(CLI::App& app);
CommandAction add_run_command(CLI::App& app);
CommandAction add_render_command(CLI::App& app);
CommandAction add_compare_command(CLI::App& app);
CommandAction add_analyze_command(CLI::App& app);
CommandAction add_sweep_command(CLI::App& app);
CommandAction add_reproduce_command(CLI::App& app);
CommandAction add_explore_command(CLI::App& app);
CommandAction add_ladder_command(CLI::App& app);

}  // namespace ruda

namespace ruda {

// --model PATH, defaulting to the hexapod found by default_model_path()
void add_model_option(CLI::App* sub, std::string& path);

// --threads T, 0 meaning every core
void add_threads_option(CLI::App* sub, int& threads);

// a seed's check: a decimal integer in [0, 2^64 - 1], as a config's "seed" (CLI11 alone reads
// -1 and 2^64 both as 2^64 - 1)
CLI::Validator seed_check();

// DART's collision detector and floor, checked as a run's config checks them (dart_backend.h)
CLI::Validator dart_collision_check();
CLI::Validator dart_floor_check();

// refuses, before any work, a batch of n items of bytes_each that would take more than half this
// machine's memory (std::invalid_argument naming the option, the need and the memory)
void check_batch_fits(long long n, std::size_t bytes_each, const std::string& option);

// the controllers a command runs and the model they belong to: the elites `select` picks (as
// ruda render's --select) from a finished run, on the run's own model; or a genome file's; or
// `random` random ones from `seed`; those two on `model`. throws naming what is wrong
struct Controllers {
  std::vector<Genome> genomes;
  std::string source;  // in words, for reports
  std::string model;   // the model file they run on
};
Controllers load_controllers(const std::string& run, const std::string& select,
                             const std::string& genome_file, long long random, std::uint64_t seed,
                             const std::string& model);

// --mpi-timeout S: how long a silent MPI worker holding genomes is waited for (mpi_session.h)
void add_mpi_timeout_option(CLI::App* sub);

}  // namespace ruda
