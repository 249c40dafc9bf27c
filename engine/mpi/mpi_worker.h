// A worker rank of an MPI job: evaluates the genomes rank 0 sends until rank 0 says stop.
//
// Its main thread talks MPI; an OpenMP team (one mjData per thread, over one shared mjModel)
// takes genomes from a lock-free work queue as chunks arrive and pushes finished evaluations
// into a ResultQueue, which the main thread drains into result messages. The team never waits
// for a whole chunk, so no thread idles at a chunk's end while others finish.
#pragma once

namespace ruda {

// serves rank 0 until its kShutdown; threads <= 0 means OpenMP's default (the cores this rank
// may use). throws std::runtime_error on a broken message or a failed MPI call; a model that
// cannot be loaded is reported to rank 0 instead (kFailed), which ends the job with that error
void serve_mpi_worker(int threads);

}  // namespace ruda
