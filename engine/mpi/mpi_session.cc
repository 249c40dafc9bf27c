#include "engine/mpi/mpi_session.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "engine/mpi/mpi_session_state.h"

namespace ruda {
namespace {

MpiWorld g_world;
std::atomic<bool> g_outstanding{false};
double g_timeout_s = 120;

}  // namespace

MpiWorld& mpi_world_to_set() { return g_world; }

int mpi_announced_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    if (const char* v = std::getenv(name)) return std::atoi(v);
  }
  return 0;
}

const MpiWorld& mpi_world() { return g_world; }

void mpi_set_timeout(double seconds) {
  if (!(seconds > 0) || !std::isfinite(seconds)) {
    throw std::invalid_argument("--mpi-timeout must be a positive number of seconds");
  }
  g_timeout_s = seconds;
}
double mpi_timeout() { return g_timeout_s; }

void mpi_set_work_outstanding(bool outstanding) { g_outstanding.store(outstanding); }
bool mpi_work_outstanding() { return g_outstanding.load(); }

}  // namespace ruda
