// Which evaluator a process uses: the MPI one on rank 0 of an MPI job with workers, the local
// OpenMP one otherwise (a process started without MPI, or a job of one rank). Results are the
// same either way, bit for bit. This and mpi_session.h are the MPI part's interface: a build
// without MPI links mpi_stub.cc behind them.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "engine/evaluator.h"

namespace ruda {

struct EpisodePlan;

// what crossing the network has cost so far (since the evaluator was made)
struct MpiTraffic {
  std::int64_t evaluations = 0;
  std::uint64_t bytes_sent = 0, bytes_received = 0;  // rank 0's, genomes out, results in
  // CPU seconds of rank 0's communication thread and of the workers' communicating threads
  // (as they report it), idle polling included: what MPI takes from the simulation
  double coordinator_busy_s = 0;
  double worker_busy_s = 0;
  // the communication thread's wakings and the result messages it received: what its CPU
  // time is spent on, besides the results themselves
  std::int64_t coordinator_wakes = 0, result_messages = 0;
};

// m is the model loaded from model_path on this process (checked here, used by the local
// evaluator, which it must outlive); threads is the local evaluator's (workers choose their
// own); the MPI one waits mpi_timeout() for a silent worker
std::unique_ptr<Evaluator> make_evaluator(const mjModel* m, const std::string& model_path,
                                          int threads);

// the MPI evaluator over this job's workers (mpi_has_workers()); throws std::runtime_error in a
// build without MPI. episode_seconds > 0 shortens every episode (see shorten_episodes), for
// benchmarks only
std::unique_ptr<Evaluator> make_mpi_evaluator(const std::string& model_path, double timeout_s,
                                              double episode_seconds = 0);

// cuts plan's episodes to `seconds` (whole physics steps, at least one): cheap evaluations that
// expose the per-evaluation cost of distributing them (ruda bench --mpi --episode-seconds). their
// results are not a run's. seconds <= 0 or >= the plan's episode leaves it as it is
void shorten_episodes(EpisodePlan& plan, double seconds);

// the traffic of an MPI evaluator so far; nothing for any other evaluator
std::optional<MpiTraffic> mpi_traffic(const Evaluator& evaluator);

}  // namespace ruda
