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
#include "tasks/run/run_folder.h"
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

// throws when two of dirs name one folder (a run counted twice would weigh twice in every test)
}  // namespace

void refuse_repeated_folders(const std::vector<std::string>& dirs, const std::string& what,
                             const std::string& each) {
  std::map<fs::path, std::string> seen;
  for (const auto& d : dirs) {
    std::error_code ec;
    fs::path key = fs::weakly_canonical(fs::path(d), ec);
    if (ec) key = fs::path(d).lexically_normal();
    const auto [at, fresh] = seen.emplace(key, d);
    if (!fresh) {
      throw std::runtime_error(what + " " + d + " is given twice (also as " + at->second +
                               "): each " + each + " once");
    }
  }
}

AnalysisSummary analyze_runs(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.empty()) throw std::invalid_argument("no run folders to analyse");
  refuse_repeated_folders(dirs, "run folder", "run");
  return analyze_records(read_run_records(dirs), out);
}

AnalysisSummary analyze_finished_runs(const std::vector<std::string>& dirs,
                                      const std::string& out) {
  if (dirs.empty()) throw std::invalid_argument("no run folders to analyse");
  refuse_repeated_folders(dirs, "run folder", "run");
  std::vector<std::string> finished, missing;
  for (const auto& d : dirs) {
    const RunFolder run(d);
    if (!fs::exists(run.path())) {
      missing.push_back(d + " (not started)");
    } else if (run.is_run() && !run.finished()) {
      missing.push_back(d + " (unfinished)");
    } else {
      finished.push_back(d);  // or not a run folder at all, which read_run_records refuses
    }
  }
  if (finished.empty()) {
    throw std::runtime_error(
        "none of the " + std::to_string(dirs.size()) + " runs has finished: " + missing.front() +
        (missing.size() > 1 ? " and " + std::to_string(missing.size() - 1) + " more"
                            : std::string()));
  }
  return analyze_records(read_run_records(finished), out, missing);
}

AnalysisSummary analyze_records(const std::vector<RunRecord>& runs, const std::string& out,
                                const std::vector<std::string>& missing) {
  if (runs.empty()) throw std::invalid_argument("no run folders to analyse");
  const RunGroups groups = group_runs(runs);

  const fs::path folder(out);
  analysis::FigureScript figures = analysis::start_figure_script(folder);
  AnalysisSummary summary;
  summary.runs = static_cast<int>(runs.size());
  summary.groups = static_cast<int>(groups.size());
  std::ostringstream md;
  analysis::write_report_heading(md, runs.size());
  summary.missing = missing;
  if (!missing.empty()) {
    // a grid with holes is analysed as far as it goes, and says so before any figure
    md << "**" << missing.size() << " of " << runs.size() + missing.size()
       << " runs are missing** (not in any table or figure below):\n\n";
    for (const auto& m : missing) md << "- " << m << "\n";
    md << "\n";
  }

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
