// The analysis's numbers: final.csv, stats.csv and the report's tables (analysis_parts.h).
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "engine/util/atomic_file.h"
#include "engine/util/number_format.h"
#include "engine/util/text_quoting.h"
#include "tasks/analysis/analysis_parts.h"
#include "tasks/analysis/run_metrics.h"
#include "tasks/analysis/statistics.h"
#include "tasks/hexapod/hand_coded_grids.h"
#include "tasks/hexapod/hexapod_qd_metrics.h"

namespace ruda::analysis {
namespace {

constexpr double kSignificance = 0.05;

const std::vector<double>& finals_of(const FinalValues& finals, const std::string& task,
                                     const std::string& variant, const MetricSpec& m) {
  return finals.at({task, variant}).at(metric_id(m));
}

// the run's value, NaN dropped by the tests (relevant_share of a 1-elite archive)
std::vector<double> defined(const std::vector<double>& v) {
  std::vector<double> out;
  for (double x : v) {
    if (!std::isnan(x)) out.push_back(x);
  }
  return out;
}

// per variant: the median and interquartile range of every metric across replications
void append_finals_table(const std::string& task, const std::vector<std::string>& variants,
                         const RunGroups& groups, const FinalValues& finals, std::ostream& md) {
  const std::vector<MetricSpec> metrics = task_metrics(task);
  md << "## " << task << "\n\n| variant | runs";
  for (const auto& m : metrics) md << " | " << metric_label(m, task);
  md << " |\n|---|---";
  for (std::size_t k = 0; k < metrics.size(); ++k) md << "|---";
  md << "|\n";
  for (const auto& v : variants) {
    md << "| " << v << " | " << groups.at({task, v}).size();
    for (const auto& m : metrics) {
      const auto& x = finals_of(finals, task, v, m);
      const auto iqr = interquartile_range(x);
      md << " | " << format_number(median(x), 4) << " [" << format_number(iqr[0], 3) << ", "
         << format_number(iqr[1], 3) << "]";
    }
    md << " |\n";
  }
  md << "\nMedian [25th, 75th percentile] across replications. Coverage is the share of the "
        "space's 15 625 cells holding an elite (with fitness >= f_min where one is given; "
     << (diversity_fitness(task) == EliteFitness::kOrientation
             ? "here the orientation error of a circular trajectory, for every variant"
             : "here the task's own score of each elite")
     << "); relevant_share the share of elites near the task's 10 best "
        "(tasks/analysis/run_metrics.h). QD-score, max and mean fitness are the standard QD "
        "metrics (pyribs, QDax) of every elite's QD fitness, "
     << qd_fitness_unit(task) << ", measured alike for every variant: QD-score = sum over the "
     << "grid's filled cells of (the cell's best fitness - offset), offset "
     << format_number(qd_score_offset(parse_task(task)), 4)
     << " (the fitness's lower bound; tasks/hexapod/hexapod_qd_metrics.h).\n\n";
}

// one metric's family: every pair of variants, Holm-Bonferroni within it; returns its size
int append_metric_tests(const std::string& task, const std::vector<std::string>& variants,
                        const MetricSpec& m, const FinalValues& finals, std::ostream& md,
                        std::string& stats_csv) {
  std::vector<RankSumResult> tests;
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    for (std::size_t j = i + 1; j < variants.size(); ++j) {
      const auto a = defined(finals_of(finals, task, variants[i], m));
      const auto b = defined(finals_of(finals, task, variants[j], m));
      if (a.empty() || b.empty()) continue;
      tests.push_back(wilcoxon_rank_sum(a, b));
      pairs.emplace_back(variants[i], variants[j]);
    }
  }
  std::vector<double> p;
  for (const auto& t : tests) p.push_back(t.p);
  if (tests.empty()) return 0;
  const auto adjusted = holm_bonferroni(p);
  const std::string id = metric_id(m), label = metric_label(m, task);
  for (std::size_t k = 0; k < tests.size(); ++k) {
    const auto a = defined(finals_of(finals, task, pairs[k].first, m));
    const auto b = defined(finals_of(finals, task, pairs[k].second, m));
    const bool significant = adjusted[k] < kSignificance;
    stats_csv += task + "," + id + "," + pairs[k].first + "," + pairs[k].second + "," +
                 std::to_string(a.size()) + "," + std::to_string(b.size()) + "," +
                 format_number(median(a)) + "," + format_number(median(b)) + "," +
                 format_number(tests[k].w) + "," + format_number(tests[k].p) + "," +
                 format_number(adjusted[k]) + "," + (significant ? "true" : "false") + "," +
                 (tests[k].exact ? "exact" : "normal") + "\n";
    md << "| " << label << " | " << pairs[k].first << " | " << pairs[k].second << " | "
       << format_number(median(a), 4) << " | " << format_number(median(b), 4) << " | "
       << format_number(tests[k].p, 3) << " | " << format_number(adjusted[k], 3)
       << (significant ? " *" : "") << " |\n";
  }
  return static_cast<int>(tests.size());
}

}  // namespace

void write_report_heading(std::ostream& md, std::size_t runs) {
  md << "# Analysis of " << runs << " runs\n\n"
     << "Runs grouped by task and variant; medians and interquartile ranges are across the "
        "replications (seeds) of a group. \"Fitness\" is the task's own score of each elite "
        "(forward: final x; halfroll: -|pitch + pi/2|; navigation: distance travelled), since "
        "RUDA and R-MeS have no QD fitness; navigation's diversity analysis (its grids, its "
        "coverage given a minimum fitness) uses the orientation error of a circular trajectory "
        "instead, computed for every variant's elites, as the paper does (Section 5.2.2).\n\n";
}

FinalValues write_final_csv(const RunGroups& groups, const std::filesystem::path& folder) {
  // one column per metric of any task present, in the order the tasks list them; a cell is
  // empty where the run's task has no such metric
  std::vector<std::string> columns;
  for (const auto& [key, g] : groups) {
    for (const auto& m : task_metrics(key.first)) {
      if (std::find(columns.begin(), columns.end(), metric_id(m)) == columns.end()) {
        columns.push_back(metric_id(m));
      }
    }
  }
  std::string final_csv = "task,variant,seed,dir";
  for (const auto& c : columns) final_csv += "," + c;
  final_csv += ",archive_size\n";
  FinalValues finals;
  for (const auto& [key, g] : groups) {
    for (const RunRecord* r : g) {
      final_csv += key.first + "," + key.second + "," + std::to_string(r->config.seed) + "," +
                   csv_cell(r->dir);
      std::map<std::string, double> values;
      for (const auto& m : task_metrics(key.first)) {
        values[metric_id(m)] = run_metric(*r, m);
        finals[key][metric_id(m)].push_back(values[metric_id(m)]);
      }
      for (const auto& c : columns) {
        // appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "literal" + std::string
        final_csv += ',';
        if (values.count(c) && !std::isnan(values[c])) final_csv += format_number(values[c], 10);
      }
      final_csv += ',';
      final_csv += std::to_string(r->archive.elites.size()) + "\n";
    }
  }
  write_file_atomically((folder / "final.csv").string(), final_csv);
  return finals;
}

std::string stats_csv_header() {
  return "task,metric,variant_a,variant_b,n_a,n_b,median_a,median_b,w,p,p_holm,"
         "significant,method\n";
}

int append_task_tables(const std::string& task, const std::vector<std::string>& variants,
                       const RunGroups& groups, const FinalValues& finals, std::ostream& md,
                       std::string& stats_csv) {
  append_finals_table(task, variants, groups, finals, md);
  if (variants.size() <= 1) {
    md << "One variant only: no comparisons.\n\n";
    return 0;
  }
  md << "Wilcoxon rank-sum tests (two-sided; exact without ties and up to 50 runs a side, "
        "otherwise the normal approximation with tie correction), Holm-Bonferroni adjusted "
        "within each metric; * significant at 0.05.\n\n| metric | a | b | median a | median b "
        "| p | p (Holm) |\n|---|---|---|---|---|---|---|\n";
  int comparisons = 0;
  for (const auto& m : task_metrics(task)) {
    comparisons += append_metric_tests(task, variants, m, finals, md, stats_csv);
  }
  md << "\n";
  return comparisons;
}

}  // namespace ruda::analysis
