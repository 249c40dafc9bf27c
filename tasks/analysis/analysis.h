// ruda analyze: the paper's evaluation from run folders. Runs are grouped by (task, variant);
// across the replications of each group it draws the score curves (Fig. 3), the archives
// (Fig. 2), the Duty-Factor and Body-Orientation grids (Figs. 4, 5) and the coverage given a
// minimum fitness (Fig. 6) and the standard QD metrics over the iterations (qd-metrics-TASK:
// QD-score, coverage, max and mean fitness, hexapod_qd_metrics.h), and tests the variants
// against each other (Wilcoxon rank-sum, Holm-Bonferroni per family). "Fitness" here is the task's
// per-elite score (elite_task_score): RUDA and R-MeS have no QD fitness, and the task is what is
// compared; for navigation's diversity (grids, coverage given f_min) the orientation error of every
// elite. The per-run metrics are run_metrics.h's (task_metrics).
//
//   report.md                    tables and the figures, by relative path
//   final.csv                    per run: final task and container scores, coverages (% of the
//                                grid's cells), QD-scores, max and mean fitness, archive size
//   stats.csv                    every comparison: medians, W, p, Holm-adjusted p, significance
//   figures/*.png                the figures
//   data/*.csv                   the numbers behind each figure
#pragma once

#include <string>
#include <vector>

#include "tasks/run/run_records.h"

namespace ruda {

struct AnalysisSummary {
  int runs = 0, groups = 0, figures = 0, comparisons = 0;
  std::string report;                // path of report.md
  std::vector<std::string> missing;  // "FOLDER (unfinished)" or "FOLDER (not started)"
};

// throws std::runtime_error when one folder of dirs is given twice, under any spelling ("WHAT
// DIR is given twice (also as OTHER): each EACH once")
void refuse_repeated_folders(const std::vector<std::string>& dirs, const std::string& what,
                             const std::string& each);

// reads every run folder, analyses and writes into out (created); throws std::runtime_error
// naming a run folder that is not finished or malformed, and std::invalid_argument for no runs
AnalysisSummary analyze_runs(const std::vector<std::string>& run_dirs, const std::string& out);

// the same for a grid that may have holes (ruda analyze; a sweep's analysis job on a cluster):
// a folder with a config.json but no summary.json (unfinished) or none at all (never started)
// is left out and listed as missing, in the summary and report.md. throws std::runtime_error
// naming a folder that is not a run folder or is malformed, or when no run has finished
AnalysisSummary analyze_finished_runs(const std::vector<std::string>& run_dirs,
                                      const std::string& out);

// the same from runs already read (read_run_records), so that a caller reading them for other
// work too reads each archive once; missing: as AnalysisSummary's, reported
AnalysisSummary analyze_records(const std::vector<RunRecord>& runs, const std::string& out,
                                const std::vector<std::string>& missing = {});

}  // namespace ruda
