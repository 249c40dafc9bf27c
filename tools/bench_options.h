// What ruda bench's files share (bench_command.cc, bench_costs.cc): its options, and the
// benchmarks each file runs.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

namespace ruda {

struct BenchOptions {
  std::string model;
  int threads = 0;
  bool json = false;
  double seconds = 6;
  std::uint64_t seed = 1;
  bool convergence = false;
  bool testspeed = false;
  bool qd = false;
  bool encoder = false;
  int rows = 5000;
  int epochs = 5;
  int batch = 20000;
  bool render = false;
  bool servo = false;                                        // --servo: the servo's accuracy
  std::string against, genome_file, run, select = "top:20";  // --servo's controllers
  bool mpi = false, mpi_round = false;
  std::vector<int> ranks = {1, 2, 3};
  int rounds = 3;
  double episode_seconds = 3;  // --mpi only
  int frames = 60;
  int clip_runs = 3;
  int archive_size = 5000;
  std::vector<int> cores = {2, 16, 32, 128, 160, 512, 2048};  // --qd's projection
  int controllers = 200;
  std::vector<double> timesteps = {0.001, 0.002, 0.004, 0.005, 0.01};
  double reference = 0.0005;
};

// "N hardware threads", for reports
std::string machine_description();

// the QD core's costs at --archive-size and the projected paper-length run (ruda bench --qd)
int run_qd(const BenchOptions& o, const mjModel* m);
// the auto-encoder's training, profiled (ruda bench --encoder)
int run_encoder(const BenchOptions& o);
// offscreen rendering (ruda bench --render)
int run_render(const BenchOptions& o, const mjModel* m);

}  // namespace ruda
