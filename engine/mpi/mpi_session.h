// This process's place in an MPI job: whether mpirun or srun started it, its rank, and the
// job's start and end. Rank 0 coordinates (runs the QD loop and sends genomes out); every other
// rank is a worker that evaluates them (mpi_worker.h).
//
// MPI is optional: a build without it (CMake RUDA_MPI) links mpi_stub.cc, where every process
// is a local one, and one started by an MPI launcher with several ranks is refused, since each
// would run the whole job.
#pragma once

#include <string>

namespace ruda {

struct MpiWorld {
  bool active = false;  // MPI was initialised: this process is one rank of an MPI job
  int rank = 0;
  int size = 1;
  std::string host;  // this rank's processor name
};

// whether this ruda was built with MPI
bool mpi_built();

// what a command that needs MPI says in a build without it
inline constexpr const char* kMpiMissing =
    "this ruda was built without MPI (install libopenmpi-dev and configure with -DRUDA_MPI=ON)";

// joins the MPI job when an MPI launcher started this process (its environment says so);
// otherwise does nothing. throws std::runtime_error when launched with several ranks but built
// without MPI, or when srun started several tasks that MPI does not see as one job
void mpi_start(int* argc, char*** argv);

// the job as mpi_start() found it (a local process: inactive, rank 0 of 1)
const MpiWorld& mpi_world();

// rank 0 of a job with workers: whether this rank coordinates workers
inline bool mpi_has_workers() { return mpi_world().active && mpi_world().size > 1; }

// ends this rank's part of the job. on rank 0: tells every worker to stop, then finalises.
// call it once every evaluator is gone; a no-op for a local process
void mpi_finish();

// ends the whole job at once (every rank), after an error that leaves workers unreachable
// or busy: a worker that stopped answering, or an evaluator dropped in the middle of a batch
[[noreturn]] void mpi_abort(int code);

// seconds a worker holding genomes may stay silent before the job is ended (--mpi-timeout);
// 120 unless set. throws std::invalid_argument unless positive and finite
void mpi_set_timeout(double seconds);
double mpi_timeout();

// set by the MPI evaluator while workers hold genomes of an unfinished batch: mpi_finish()
// could then not end the job cleanly, and main() aborts it instead
void mpi_set_work_outstanding(bool outstanding);
bool mpi_work_outstanding();

}  // namespace ruda
