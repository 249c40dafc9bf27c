// A sweep as a Slurm job array: the runs a plan still has to do (sweep.h), written as the
// tasks file of an sbatch array script, and the script of the job that analyses the sweep when
// the array has ended (submitted with --dependency=afterany). Every array task runs `ruda run`
// with the local sweep's arguments into the same run folders, so skipping finished runs,
// resuming interrupted ones and `ruda analyze` are the local sweep's.
//
//   SWEEP/slurm/tasks-HASH.tsv   one run a line: run folder, log, then `ruda run` and its
//                                arguments, tab-separated (HASH: of the content, so an array
//                                still running keeps reading its own lines after a re-plan)
//   SWEEP/slurm/array.sbatch     array task i runs lines i*K+1 .. i*K+K, K = runs per node,
//                                each with cpus-per-run threads (with MPI under
//                                `srun --mpi=pmix --exact -n R`)
//   SWEEP/slurm/analysis.sbatch  the analysis, reporting the runs still missing
//   SWEEP/logs/                  each run's log (as locally) and Slurm's slurm-JOB_TASK.out
//
// A time limit or a preemption sends SIGTERM 60 s ahead (--signal=B:TERM@60): `ruda run`
// writes a checkpoint and stops; a requeued task, or the array submitted again, resumes it.
#pragma once

#include <string>
#include <vector>

#include "tasks/run/sweep.h"

namespace ruda {

struct SlurmOptions {
  std::string partition;  // empty: the cluster's default
  std::string time;       // per array task, [D-]HH:MM:SS; empty: the partition's default
  int cpus_per_run = 1;   // each run's threads (and each MPI rank's, with mpi_ranks > 1)
  int runs_per_node = 1;  // runs side by side in one array task, sharing its node
  int mpi_ranks = 1;      // > 1: each run is `srun -n R ruda run ...` over R ranks
};

// one-line errors for options sbatch would refuse or misread; throws std::invalid_argument
void check_slurm_options(const SlurmOptions& options);

// throws std::invalid_argument when the working folder or the sweep's folder `out` holds white
// space, which #SBATCH lines cannot take: called before anything is created
void check_folders_for_slurm(const std::string& out);

// what the analysis job runs: `analyze` always, or `complete` instead when every run of the
// grid has finished (ruda reproduce: the claims need the whole grid)
struct SlurmAnalysis {
  std::vector<std::string> analyze, complete;
};

struct SlurmScripts {
  std::string array_script;  // empty when the plan has nothing left to run
  std::string tasks_file, analysis_script;
  int runs = 0, array_tasks = 0, cpus_per_task = 0;
};

// the tasks file's line for one run: its folder, its log, its arguments, tab-separated
std::string slurm_task_line(const SweepJob& job);

// the scripts' text, for a plan of runs in folder (absolute), started from workdir
std::string slurm_array_script(const SweepPlan& plan, const SlurmOptions& options,
                               const std::string& tasks_file, const std::string& workdir);
std::string slurm_analysis_script(const SweepPlan& plan, const SlurmOptions& options,
                                  const SlurmAnalysis& analysis, const std::string& workdir);

// checks the options, writes the tasks file and both scripts into plan.folder/slurm/
// (atomically); the runs are planned with options.cpus_per_run threads (SweepOptions::threads)
SlurmScripts write_slurm_scripts(const SweepPlan& plan, const SlurmOptions& options,
                                 const SlurmAnalysis& analysis);

}  // namespace ruda
