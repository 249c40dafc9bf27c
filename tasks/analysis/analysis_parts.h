// Private to tasks/analysis: what the parts of analyze_runs share. analysis.cc groups the runs
// and orders the outputs; analysis_tables.cc writes final.csv, stats.csv and the report's
// tables; analysis_figures.cc the gnuplot script and the data files behind the figures.
#pragma once

#include <filesystem>
#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "tasks/run/run_records.h"

namespace ruda::analysis {

using Key = std::pair<std::string, std::string>;  // (task, variant)

// the replications of each (task, variant), by seed
using RunGroups = std::map<Key, std::vector<const RunRecord*>>;

// each group's final value of every metric, one per replication: key -> metric -> values
using FinalValues = std::map<Key, std::map<std::string, std::vector<double>>>;

// --- tables (analysis_tables.cc) ---

// the report's title and how to read it
void write_report_heading(std::ostream& md, std::size_t runs);

// final.csv in folder: every run's final metrics; returns them per group for the tables
FinalValues write_final_csv(const RunGroups& groups, const std::filesystem::path& folder);

// the header line of stats.csv
std::string stats_csv_header();

// one task's table of final metrics and, with more than one variant, its rank-sum tests (rows
// appended to stats_csv); returns the number of comparisons
int append_task_tables(const std::string& task, const std::vector<std::string>& variants,
                       const RunGroups& groups, const FinalValues& finals, std::ostream& md,
                       std::string& stats_csv);

// --- figures (analysis_figures.cc) ---

// one gnuplot script for every figure, and the pngs it draws
struct FigureScript {
  std::filesystem::path figures, data;  // where the pngs and the numbers behind them go
  std::string script;
  std::vector<std::string> outputs;
};

// creates folder/figures and folder/data, and a script with its terminal set
FigureScript start_figure_script(const std::filesystem::path& folder);

// one task's figures: score curves (Fig. 3), archives and grids of each group's first
// replication (Figs. 2, 4, 5), coverage given a minimum fitness (Fig. 6). writes their data
// files, adds them to the script and links them from md
void append_task_figures(const std::string& task, const std::vector<std::string>& variants,
                         const RunGroups& groups, FigureScript& figures, std::ostream& md);

}  // namespace ruda::analysis
