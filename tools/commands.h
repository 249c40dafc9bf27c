// The CLI's subcommands: each registers its options on the app and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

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

}  // namespace ruda

namespace ruda {

// --model PATH, defaulting to the hexapod found by default_model_path()
void add_model_option(CLI::App* sub, std::string& path);

// --threads T, 0 meaning every core
void add_threads_option(CLI::App* sub, int& threads);

// a seed's check: a decimal integer in [0, 2^64 - 1], as a config's "seed" (CLI11 alone reads
// -1 and 2^64 both as 2^64 - 1)
CLI::Validator seed_check();

// refuses, before any work, a batch of n items of bytes_each that would take more than half this
// machine's memory (std::invalid_argument naming the option, the need and the memory)
void check_batch_fits(long long n, std::size_t bytes_each, const std::string& option);

// --mpi-timeout S: how long a silent MPI worker holding genomes is waited for (mpi_session.h)
void add_mpi_timeout_option(CLI::App* sub);

}  // namespace ruda
