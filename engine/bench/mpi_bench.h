// ruda bench --mpi: the local and the MPI evaluation paths side by side (mpi_bench.cc).
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ruda {

struct MpiBenchOptions {
  std::string model;
  int threads = 0;  // simulating cores in every configuration (0: every core)
  double seconds = 6;
  std::uint64_t seed = 1;
  bool json = false;
  std::vector<int> ranks = {1, 2, 3};
  int rounds = 3;
  // below 3: every episode cut to this, local and MPI alike (see shorten_episodes), so that
  // evaluations are cheap enough to expose rank 0's cost per evaluation
  double episode_seconds = 3;
};

// runs every configuration (local, then mpirun -np R for each R) for o.rounds alternating
// rounds and prints the table; needs MPI and mpirun
int run_mpi_bench(const MpiBenchOptions& o);

// one measurement through this process's evaluator (local, or MPI when under mpirun): prints
// one JSON line
int run_mpi_bench_round(const MpiBenchOptions& o, const mjModel* m);

}  // namespace ruda
