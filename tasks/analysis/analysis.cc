// analyze_runs: reads the runs, groups them and puts the parts together in the report's order:
// per task its tables (analysis_tables.cc), then its figures (analysis_figures.cc).
#include "tasks/analysis/analysis.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>

#include "engine/util/atomic_file.h"
#include "tasks/analysis/analysis_parts.h"
#include "tasks/analysis/gnuplot.h"
#include "tasks/run/run_records.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using analysis::RunGroups;

// the runs by (task, variant), each group's replications by seed
RunGroups group_runs(const std::vector<RunRecord>& runs) {
  RunGroups groups;
  for (const auto& r : runs) groups[{r.config.task, r.config.variant}].push_back(&r);
  for (auto& [key, g] : groups) {
    std::sort(g.begin(), g.end(), [](auto* a, auto* b) { return a->config.seed < b->config.seed; });
  }
  return groups;
}

// task -> its variants, in the groups' order
std::map<std::string, std::vector<std::string>> variants_by_task(const RunGroups& groups) {
  std::map<std::string, std::vector<std::string>> variants_of;
  for (const auto& [key, g] : groups) variants_of[key.first].push_back(key.second);
  return variants_of;
}

}  // namespace

AnalysisSummary analyze_runs(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.empty()) throw std::invalid_argument("no run folders to analyse");
  return analyze_records(read_run_records(dirs), out);
}

AnalysisSummary analyze_records(const std::vector<RunRecord>& runs, const std::string& out) {
  if (runs.empty()) throw std::invalid_argument("no run folders to analyse");
  const RunGroups groups = group_runs(runs);

  const fs::path folder(out);
  analysis::FigureScript figures = analysis::start_figure_script(folder);
  AnalysisSummary summary;
  summary.runs = static_cast<int>(runs.size());
  summary.groups = static_cast<int>(groups.size());
  std::ostringstream md;
  analysis::write_report_heading(md, runs.size());

  const analysis::FinalValues finals = analysis::write_final_csv(groups, folder);
  std::string stats_csv = analysis::stats_csv_header();
  for (const auto& [task, variants] : variants_by_task(groups)) {
    summary.comparisons +=
        analysis::append_task_tables(task, variants, groups, finals, md, stats_csv);
    analysis::append_task_figures(task, variants, groups, figures, md);
  }
  write_file_atomically((folder / "stats.csv").string(), stats_csv);
  run_gnuplot(figures.script, (folder / ".figures.gp").string(), figures.outputs);
  summary.figures = static_cast<int>(figures.outputs.size());
  summary.report = (folder / "report.md").string();
  write_file_atomically(summary.report, md.str());
  return summary;
}

}  // namespace ruda
