#include "tasks/run/run_records.h"

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/util/file_read.h"
#include "tasks/hexapod/downstream_task.h"
#include "tasks/hexapod/hexapod_qd_metrics.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, ',')) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.emplace_back();
  return cells;
}

}  // namespace

RunRecord read_run_record(const std::string& dir) {
  RunRecord r;
  r.dir = dir;
  const fs::path folder(dir);
  if (!fs::exists(folder / "config.json"))
    throw std::runtime_error(dir + " is not a run folder (no config.json)");
  read_config_file((folder / "config.json").string(), r.config);
  const fs::path summary_path = folder / "summary.json";
  if (!fs::exists(summary_path)) {
    throw std::runtime_error(dir + " has not finished (no summary.json)");
  }
  const std::string summary_text = read_file(summary_path.string(), "", kMaxTextFileBytes);
  nlohmann::json summary_json;
  try {
    summary_json = nlohmann::json::parse(summary_text);
    r.final_task_score = summary_json.at("task_score").get<double>();
    r.final_container_score = summary_json.at("container_score").get<double>();
    r.evaluations = summary_json.value("evaluations", 0.0);
    r.wall_s = summary_json.value("wall_s", 0.0);
    r.evals_per_s = summary_json.value("evals_per_s", 0.0);
  } catch (const std::exception& e) {
    throw std::runtime_error(summary_path.string() + ": " + e.what());
  }

  // the score columns of progress.csv, found by name
  const fs::path progress_path = folder / "progress.csv";
  std::istringstream progress(read_file(progress_path.string(), "", kMaxTextFileBytes));
  std::string line;
  if (!progress || !std::getline(progress, line))
    throw std::runtime_error("cannot read " + progress_path.string());
  const auto header = split(line);
  auto find_column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    return header.size();
  };
  auto column = [&](const std::string& name) {
    const std::size_t i = find_column(name);
    if (i == header.size())
      throw std::runtime_error(progress_path.string() + " has no column " + name);
    return i;
  };
  const std::size_t it = column("iteration"), task = column("task_score"),
                    container = column("container_score");
  // the QD metrics' columns, where the folder has them all
  std::vector<std::size_t> qd_columns;
  for (const char* name : kQdMetricColumns) {
    qd_columns.push_back(find_column(name));
    if (qd_columns.back() == header.size()) {
      qd_columns.clear();
      break;
    }
  }
  auto number = [](const std::string& cell) {
    return cell.empty() ? std::numeric_limits<double>::quiet_NaN() : std::stod(cell);
  };
  int row = 1;
  while (std::getline(progress, line)) {
    ++row;
    const auto cells = split(line);
    if (cells.size() != header.size()) {
      throw std::runtime_error(progress_path.string() + ": row " + std::to_string(row) + " has " +
                               std::to_string(cells.size()) + " cells, the header " +
                               std::to_string(header.size()));
    }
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
      throw std::runtime_error(progress_path.string() + ": row " + std::to_string(row) +
                               " is not numeric");
    }
  }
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
