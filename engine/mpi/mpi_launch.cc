// Joining and leaving an MPI job: the part of the session that calls MPI (mpi_stub.cc stands in
// for it in a build without MPI).
#include <mpi.h>

#include <cstdlib>
#include <stdexcept>
#include <string>

#include "engine/mpi/mpi_messages.h"
#include "engine/mpi/mpi_session.h"
#include "engine/mpi/mpi_session_state.h"

namespace ruda {

namespace {

// PMIx and PMI are how mpirun and srun --mpi=... hand a process its place in the job
bool launched_by_mpi() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) {
    if (std::getenv(name)) return true;
  }
  return false;
}

}  // namespace

bool mpi_built() { return true; }

void mpi_start(int* argc, char*** argv) {
  MpiWorld& world = mpi_world_to_set();
  const int announced = mpi_announced_size();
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
  world.active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world.size);
  char host[MPI_MAX_PROCESSOR_NAME];
  int length = 0;
  MPI_Get_processor_name(host, &length);
  world.host.assign(host, static_cast<std::size_t>(length));
  // the evaluator's communication thread and the main thread take turns, never at once
  if (provided < MPI_THREAD_SERIALIZED) {
    throw std::runtime_error("this MPI library cannot be called from more than one thread");
  }
  if (announced > 1 && world.size != announced) {
    throw std::runtime_error("the launcher started " + std::to_string(announced) +
                             " processes but MPI sees a job of " + std::to_string(world.size) +
                             " (srun needs --mpi=pmix or pmi2)");
  }
}

void mpi_finish() {
  MpiWorld& world = mpi_world_to_set();
  if (!world.active) return;
  if (world.rank == 0) {
    for (int w = 1; w < world.size; ++w) {
      MPI_Send(nullptr, 0, MPI_BYTE, w, kShutdownTag, MPI_COMM_WORLD);
    }
  }
  MPI_Finalize();
  world.active = false;
}

void mpi_abort(int code) {
  if (mpi_world().active) MPI_Abort(MPI_COMM_WORLD, code);
  std::exit(code);
}

}  // namespace ruda
