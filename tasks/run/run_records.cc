#include "tasks/run/run_records.h"

#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "engine/util/csv_table.h"
#include "engine/util/file_read.h"
#include "tasks/hexapod/downstream_task.h"
#include "tasks/hexapod/hexapod_qd_metrics.h"
#include "tasks/run/run_folder.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

// the summary's scores and costs
void read_summary(const fs::path& path, RunRecord& r) {
  const std::string text = read_file(path.string(), "", kMaxTextFileBytes);
  try {
    const nlohmann::json summary = nlohmann::json::parse(text);
    r.final_task_score = summary.at("task_score").get<double>();
    r.final_container_score = summary.at("container_score").get<double>();
    r.evaluations = summary.value("evaluations", 0.0);
    r.wall_s = summary.value("wall_s", 0.0);
    r.evals_per_s = summary.value("evals_per_s", 0.0);
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": " + e.what());
  }
}

// the score curves of progress.csv, and its QD metrics' where the folder has them all; columns
// found by name
void read_progress(const fs::path& path, RunRecord& r) {
  const CsvTable t = read_csv(path.string());
  auto column = [&](const std::string& name) {
    const int i = t.column(name);
    if (i < 0) throw std::runtime_error(path.string() + " has no column " + name);
    return static_cast<std::size_t>(i);
  };
  const std::size_t it = column("iteration"), task = column("task_score"),
                    container = column("container_score");
  std::vector<std::size_t> qd_columns;
  for (const char* name : kQdMetricColumns) {
    if (t.column(name) < 0) {
      qd_columns.clear();
      break;
    }
    qd_columns.push_back(static_cast<std::size_t>(t.column(name)));
  }
  auto number = [](const std::string& cell) {
    return cell.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(cell);
  };
  for (std::size_t row = 0; row < t.rows.size(); ++row) {
    const auto& cells = t.rows[row];
    try {
      if (!qd_columns.empty()) {
        r.qd_iterations.push_back(std::stoi(cells[it]));
        for (std::size_t k = 0; k < qd_columns.size(); ++k)
          r.qd_curves[kQdMetricColumns[k]].push_back(number(cells[qd_columns[k]]));
      }
      if (cells[task].empty()) continue;
      r.score_iterations.push_back(std::stoi(cells[it]));
      r.task_scores.push_back(std::stod(cells[task]));
      r.container_scores.push_back(std::stod(cells[container]));
    } catch (const std::exception&) {
      throw std::runtime_error(path.string() + ": row " + std::to_string(row + 2) +
                               " is not numeric");
    }
  }
}

}  // namespace

RunRecord read_run_record(const std::string& dir) {
  RunRecord r;
  r.dir = dir;
  const RunFolder folder(dir);
  folder.require_run();
  read_run_config_file(folder.config().string(), r.config);
  folder.require_finished();
  read_summary(folder.summary(), r);
  read_progress(folder.progress(), r);
  r.archive = read_archive_folder(dir);
  for (const auto& e : r.archive.elites) {
    r.elite_scores.push_back(elite_task_score(r.config.task_kind(), e));
  }
  return r;
}

std::vector<RunRecord> read_run_records(const std::vector<std::string>& dirs) {
  std::vector<RunRecord> runs;
  runs.reserve(dirs.size());
  for (const auto& d : dirs) runs.push_back(read_run_record(d));
  return runs;
}

}  // namespace ruda
