// ruda reproduce: the paper's claims checked on a grid of runs: ruda sweep's grid (resumable,
// local, under MPI or as a Slurm job array), ruda analyze on it, then claims.json and
// reproduction.md.
#include <cstdio>
#include <numeric>
#include <type_traits>

#include "engine/util/child_process.h"
#include "engine/util/file_read.h"
#include "engine/util/text_quoting.h"
#include "tasks/analysis/analysis.h"
#include "tasks/analysis/claims.h"
#include "tasks/analysis/reproduction.h"
#include "tools/commands.h"
#include "tools/sweep_launch.h"

namespace ruda {
namespace {

struct ReproduceOptions {
  SweepOptions sweep;
  std::string claims;  // empty: the paper's, compiled in
  SlurmRequest slurm;
};

template <typename T>
std::string joined(const std::vector<T>& values) {
  std::string out;
  for (const auto& v : values) {
    if (!out.empty()) out += ',';
    if constexpr (std::is_same_v<T, std::string>) {
      out += v;
    } else {
      out += std::to_string(v);
    }
  }
  return out;
}

// the command that repeats this grid
std::string repeat_command(const ReproduceOptions& o) {
  const SweepOptions& s = o.sweep;
  std::string c = "ruda reproduce --tasks " + joined(s.tasks) + " --variants " +
                  joined(s.variants) + " --seeds " + joined(s.seeds) + " --iterations " +
                  std::to_string(s.iterations);
  if (!s.config.empty()) c += " --config " + shell_quoted(s.config);
  if (!s.engine.empty()) c += " --engine " + s.engine;
  if (!o.claims.empty()) c += " --claims " + shell_quoted(o.claims);
  return c + " --jobs " + std::to_string(s.jobs) + " --out " + shell_quoted(s.out);
}

// the arguments of `ruda reproduce` on the same grid, run where every run has finished: nothing
// left to run, it writes the claims
std::vector<std::string> claims_command(const ReproduceOptions& o) {
  const SweepOptions& s = o.sweep;
  std::vector<std::string> c = {self_executable(), "reproduce",
                                "--tasks",         joined(s.tasks),
                                "--variants",      joined(s.variants),
                                "--seeds",         joined(s.seeds),
                                "--iterations",    std::to_string(s.iterations)};
  if (!s.config.empty()) c.insert(c.end(), {"--config", s.config});
  if (!s.engine.empty()) c.insert(c.end(), {"--engine", s.engine});
  if (!o.claims.empty()) c.insert(c.end(), {"--claims", o.claims});
  c.insert(c.end(), {"--out", s.out});
  return c;
}

int reproduce(ReproduceOptions o) {
  if (o.sweep.out.empty()) o.sweep.out = "results/reproduction";
  // the claims first: a mistake in them is found before hours of runs
  const std::vector<Claim> claims =
      o.claims.empty()
          ? paper_claims()
          : parse_claims(read_file(o.claims, "claims file", kMaxTextFileBytes), o.claims);
  if (o.slurm.slurm) {
    // the analysis job: the claims when the whole grid has finished, else the analysis with
    // the runs missing listed
    return submit_sweep_to_slurm(o.sweep, o.slurm, [&o](const SweepPlan& plan) {
      SlurmAnalysis a = sweep_analysis_job(plan);
      a.complete = claims_command(o);
      return a;
    });
  }
  const SweepPlan plan = run_sweep_grid(o.sweep);
  // each run's archive read once, for the analysis and the claims
  const std::vector<RunRecord> runs = read_run_records(plan.run_dirs);
  const AnalysisSummary analysis = analyze_records(runs, sweep_analysis_folder(plan));
  const ReproductionSummary s = write_reproduction(
      runs, claims, plan.folder, {repeat_command(o), "analysis/report.md", o.sweep.jobs});
  std::printf(
      "%d runs, %zu claims: %d hold, %d contradicted, %d not significant, %d not tested\n"
      "claims:  %s\nreport:  %s\nanalysis: %s\n",
      s.runs, claims.size(), s.holds, s.contradicted, s.not_significant, s.not_tested,
      s.claims.c_str(), s.report.c_str(), analysis.report.c_str());
  return 0;
}

}  // namespace

CommandAction add_reproduce_command(CLI::App& app) {
  auto o = std::make_shared<ReproduceOptions>();
  SweepOptions& s = o->sweep;
  // the paper's protocol by default (docs/reproducing.md for a reduced scale)
  s.tasks = task_names();
  s.variants = variant_names();
  s.seeds.resize(10);
  std::iota(s.seeds.begin(), s.seeds.end(), 1);
  s.iterations = 15000;
  CLI::App* sub = app.add_subcommand(
      "reproduce", "the paper's claims checked on a grid of runs: claims.json and reproduction.md");
  sub->add_option("--tasks", s.tasks, "tasks")->delimiter(',')->capture_default_str();
  sub->add_option("--variants", s.variants, "variants")->delimiter(',')->capture_default_str();
  sub->add_option("--seeds", s.seeds, "seeds")->delimiter(',')->capture_default_str();
  sub->add_option("--iterations", s.iterations, "iterations per run")->capture_default_str();
  sub->add_option("--jobs", s.jobs, "runs at a time (threads are shared among them)")
      ->capture_default_str();
  sub->add_option("--config", s.config,
                  "a run configuration applied to every run (e.g. "
                  "tasks/analysis/reduced_scale.json)");
  sub->add_option("--engine", s.engine, "simulator of every run: mujoco or dart")
      ->check(CLI::IsMember(engine_names()));
  sub->add_option("--claims", o->claims,
                  "claims to check (default: the paper's, tasks/analysis/paper_claims.json)");
  sub->add_option("--out", s.out,
                  "folder: runs/, logs/, analysis/, claims.json, reproduction.md "
                  "(default results/reproduction)");
  add_mpi_timeout_option(sub);
  add_slurm_options(sub, o->slurm);
  return [o] { return reproduce(*o); };
}

}  // namespace ruda
