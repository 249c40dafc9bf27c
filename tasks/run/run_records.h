// A finished run folder read back for analysis: its configuration, the score curves of
// progress.csv, the final figures and the archive.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "tasks/hexapod/qd_tasks.h"
#include "tasks/run/run_config.h"
#include "tasks/run/archive_folder.h"

namespace ruda {

struct RunRecord {
  std::string dir;
  RunConfig config;
  // the iterations at which the scores were measured (every task_period, and the last)
  std::vector<int> score_iterations;
  std::vector<double> task_scores, container_scores;
  // the standard QD metrics at every iteration: progress.csv's columns kQdMetricColumns
  // (hexapod_qd_metrics.h), by name; both empty for a folder written before ruda had them
  std::vector<int> qd_iterations;
  std::map<std::string, std::vector<double>> qd_curves;  // column -> (qd_iterations)
  double final_task_score = 0, final_container_score = 0;
  // what the run cost (summary.json; 0 where an older summary lacks them)
  double evaluations = 0, wall_s = 0, evals_per_s = 0;
  ArchiveRecords archive;
  std::vector<double> elite_scores;  // (elites) the task's score of each (elite_task_score)
};

// reads dir's config.json, progress.csv, summary.json and archive/, and scores the elites; throws
// std::runtime_error naming the file that is missing or malformed (an unfinished run has no
// summary.json)
RunRecord read_run_record(const std::string& dir);

// every folder's, in the order given
std::vector<RunRecord> read_run_records(const std::vector<std::string>& dirs);

}  // namespace ruda
