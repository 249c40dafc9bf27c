// Running a sweep's grid from the command line (ruda sweep, ruda reproduce): as child processes,
// under MPI one run at a time in this process over every rank, or as a Slurm job array.
#pragma once

#include <functional>

#include "tasks/run/slurm_array.h"
#include "tasks/run/sweep.h"
#include "tools/commands.h"

namespace ruda {

// plans the grid (sweep.h), runs what is left to do with a progress line, and returns the plan;
// throws std::runtime_error when runs failed (where their logs are and how to resume)
SweepPlan run_sweep_grid(const SweepOptions& options);

// the sweep's own analysis folder (FOLDER/analysis), checked for writing: replaced each time
// the sweep is continued, never through a symbolic link (output_folder.h)
std::string sweep_analysis_folder(const SweepPlan& plan);

// the Slurm analysis job's ruda analyze: the grid's runs into its analysis folder, the runs
// that did not finish listed as missing
SlurmAnalysis sweep_analysis_job(const SweepPlan& plan);

// --slurm and the options of its job array (slurm_array.h), and --submit
struct SlurmRequest {
  bool slurm = false, submit = false;
  SlurmOptions options;
};
void add_slurm_options(CLI::App* sub, SlurmRequest& request);

// the grid as a Slurm job array: planned with the Slurm options' threads per run, its scripts
// written, and with --submit the array submitted, then the analysis job after it (afterany);
// prints the scripts and the job ids, or the sbatch commands to run. analysis(plan): what the
// analysis job runs. throws std::runtime_error (no sbatch, sbatch failing, jobs of an earlier
// submission still queued or running: re-planning would remove their runs)
int submit_sweep_to_slurm(SweepOptions options, const SlurmRequest& request,
                          const std::function<SlurmAnalysis(const SweepPlan&)>& analysis);

}  // namespace ruda
