// Running a sweep's grid from the command line (ruda sweep, ruda reproduce): as child processes,
// or, under MPI, one run at a time in this process over every rank.
#pragma once

#include "tasks/run/sweep.h"

namespace ruda {

// plans the grid (sweep.h), runs what is left to do with a progress line, and returns the plan;
// throws std::runtime_error when runs failed (where their logs are and how to resume)
SweepPlan run_sweep_grid(const SweepOptions& options);

}  // namespace ruda
