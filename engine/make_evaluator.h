// Which evaluator a process uses: the MPI one on rank 0 of an MPI job with workers, the local
// OpenMP one otherwise (a process started without MPI, or a job of one rank). Results are the
// same either way, bit for bit.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "engine/evaluator.h"

namespace ruda {

// m is the model loaded from model_path on this process (checked here, used by the local
// evaluator, which it must outlive); threads is the local evaluator's (workers choose their
// own); the MPI one waits mpi_timeout() for a silent worker
std::unique_ptr<Evaluator> make_evaluator(const mjModel* m, const std::string& model_path,
                                          int threads);

}  // namespace ruda
