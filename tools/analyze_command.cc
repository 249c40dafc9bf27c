// ruda analyze: the paper's figures and statistics from run folders; ruda sweep: a grid of runs,
// then its analysis, here or as a Slurm job array.
#include <cstdio>

#include "engine/util/output_folder.h"
#include "tasks/analysis/analysis.h"
#include "tasks/run/sweep.h"
#include "tools/commands.h"
#include "tools/sweep_launch.h"

namespace ruda {
namespace {

int print_analysis(const AnalysisSummary& s, const std::string& out) {
  for (const auto& m : s.missing) std::printf("missing: %s\n", m.c_str());
  std::printf(
      "%d runs in %d groups: %d figures, %d comparisons\nreport: %s\nresults in %s "
      "(report.md, final.csv, stats.csv, figures/, data/)\n",
      s.runs, s.groups, s.figures, s.comparisons, s.report.c_str(), out.c_str());
  return 0;
}

int run_sweep(const SweepOptions& o) {
  const SweepPlan plan = run_sweep_grid(o);
  const std::string analysis = sweep_analysis_folder(plan);
  return print_analysis(analyze_runs(plan.run_dirs, analysis), analysis);
}

struct SweepCommand {
  SweepOptions sweep;
  SlurmRequest slurm;
};

// the Slurm array's analysis: ruda analyze on the grid's runs, those missing reported
int submit_sweep(const SweepCommand& c) {
  return submit_sweep_to_slurm(c.sweep, c.slurm, sweep_analysis_job);
}

}  // namespace

CommandAction add_analyze_command(CLI::App& app) {
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "analyze", "the paper's figures and statistics across replications, from run folders");
  auto allow_missing = std::make_shared<bool>(false), force = std::make_shared<bool>(false);
  sub->add_option("runs", *dirs, "finished run folders")->required();
  sub->add_option("--out", *out, "output folder (default results/analysis)");
  sub->add_flag("--force", *force,
                "write into an --out that already holds files, replacing ruda's own there");
  sub->add_flag("--allow-missing", *allow_missing,
                "analyse the finished runs and list the unfinished and absent ones as missing, "
                "instead of refusing them (a Slurm sweep's analysis job)");
  return [dirs, out, allow_missing, force] {
    const std::string o = out->empty() ? "results/analysis" : *out;
    check_output_folder(o, *force);
    return print_analysis(*allow_missing ? analyze_finished_runs(*dirs, o) : analyze_runs(*dirs, o),
                          o);
  };
}

CommandAction add_sweep_command(CLI::App& app) {
  auto c = std::make_shared<SweepCommand>();
  SweepOptions* o = &c->sweep;
  CLI::App* sub = app.add_subcommand(
      "sweep", "a grid of runs (tasks x variants x seeds), resumable, then ruda analyze on it");
  sub->add_option("--tasks", o->tasks, "tasks")->delimiter(',')->capture_default_str();
  sub->add_option("--variants", o->variants, "variants")->delimiter(',')->capture_default_str();
  sub->add_option("--seeds", o->seeds, "seeds")
      ->check(seed_check())
      ->delimiter(',')
      ->capture_default_str();
  sub->add_option("--iterations", o->iterations, "iterations per run")->capture_default_str();
  sub->add_option("--jobs", o->jobs,
                  "runs at a time (threads are shared among them); under MPI runs go one at a "
                  "time, each over every rank")
      ->capture_default_str();
  sub->add_option("--config", o->config, "a run configuration applied to every run");
  sub->add_option("--engine", o->engine, "simulator of every run: mujoco or dart")
      ->check(CLI::IsMember(engine_names()));
  sub->add_option("--out", o->out, "sweep folder: runs/ and analysis/ (default results/sweep)");
  add_mpi_timeout_option(sub);
  add_slurm_options(sub, c->slurm);
  return [c] { return c->slurm.slurm ? submit_sweep(*c) : run_sweep(c->sweep); };
}

}  // namespace ruda
