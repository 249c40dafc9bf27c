// The session's state as mpi_launch.cc (or mpi_stub.cc) sets it; nothing else includes this.
#pragma once

#include "engine/mpi/mpi_session.h"

namespace ruda {

MpiWorld& mpi_world_to_set();

// the number of ranks an MPI launcher announces (OpenMPI, MPICH/PMI, Slurm), 0 when none does
int mpi_announced_size();

}  // namespace ruda
