#include "engine/mpi_session.h"

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

#ifdef RUDA_HAVE_MPI
#include <mpi.h>

#include "engine/mpi_messages.h"
#endif

namespace ruda {
namespace {

MpiWorld g_world;
std::atomic<bool> g_outstanding{false};
double g_timeout_s = 120;

// the number of ranks an MPI launcher announces (OpenMPI, MPICH/PMI, Slurm), 0 when none does
int announced_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "SLURM_STEP_NUM_TASKS"}) {
    if (const char* v = std::getenv(name)) return std::atoi(v);
  }
  return 0;
}

}  // namespace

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

#ifdef RUDA_HAVE_MPI

// PMIx and PMI are how mpirun and srun --mpi=... hand a process its place in the job
static bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

bool mpi_built() { return true; }

void mpi_start(int* argc, char*** argv) {
  const int announced = announced_size();
  if (!launched_by_mpi()) {
    if (announced > 1) {
      throw std::runtime_error("srun started " + std::to_string(announced) +
                               " tasks without MPI, so each would run the whole job: use srun "
                               "--mpi=pmix (or pmi2)");
    }
    return;
  }
  int provided = 0;
  if (MPI_Init_thread(argc, argv, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
    throw std::runtime_error("MPI_Init_thread failed");
  }
  // calls report errors instead of aborting, so the error names the rank it concerns
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  g_world.active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_world.size);
  char host[MPI_MAX_PROCESSOR_NAME];
  int length = 0;
  MPI_Get_processor_name(host, &length);
  g_world.host.assign(host, static_cast<std::size_t>(length));
  // the evaluator's communication thread and the main thread take turns, never at once
  if (provided < MPI_THREAD_SERIALIZED) {
    throw std::runtime_error("this MPI library cannot be called from more than one thread");
  }
  if (announced > 1 && g_world.size != announced) {
    throw std::runtime_error("the launcher started " + std::to_string(announced) +
                             " processes but MPI sees a job of " + std::to_string(g_world.size) +
                             " (srun needs --mpi=pmix or pmi2)");
  }
}

void mpi_finish() {
  if (!g_world.active) return;
  if (g_world.rank == 0) {
    for (int w = 1; w < g_world.size; ++w) {
      MPI_Send(nullptr, 0, MPI_BYTE, w, kShutdownTag, MPI_COMM_WORLD);
    }
  }
  MPI_Finalize();
  g_world.active = false;
}

void mpi_abort(int code) {
  if (g_world.active) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

#else

bool mpi_built() { return false; }

void mpi_start(int*, char***) {
  const int announced = announced_size();
  if (announced > 1) {
    throw std::runtime_error(
        "started by an MPI launcher with " + std::to_string(announced) +
        " ranks, but this ruda was built without MPI, so each would run the whole job "
        "(install libopenmpi-dev and rebuild)");
  }
}

void mpi_finish() {}

void mpi_abort(int code) { std::exit(code); }

#endif

}  // namespace ruda
