// The analysis's numbers: final.csv, stats.csv and the report's tables (analysis_parts.h).
#include <limits>

#include "engine/util/atomic_file.h"
#include "engine/util/number_format.h"
#include "tasks/analysis/analysis_parts.h"
#include "tasks/analysis/statistics.h"
#include "tasks/hexapod/hand_coded_grids.h"

namespace ruda::analysis {
namespace {

constexpr double kSignificance = 0.05;

// the share of the space's cells an archive fills at all, in percent
double coverage(const RunRecord& r, HandCodedSpace space) {
  const auto best = best_score_per_cell(space, r.archive.elites, r.elite_scores);
  return 100 * coverage_curve(best, {-std::numeric_limits<double>::infinity()})[0];
}

struct Metric {
  const char* name;
  const char* label;
  double (*value)(const RunRecord&);
};
const Metric kMetrics[] = {
    {"task_score", "task score", [](const RunRecord& r) { return r.final_task_score; }},
    {"container_score", "container score",
     [](const RunRecord& r) { return r.final_container_score; }},
    {"coverage_duty_factor", "Duty-Factor coverage (%)",
     [](const RunRecord& r) { return coverage(r, HandCodedSpace::kDutyFactor); }},
    {"coverage_body_orientation", "Body-Orientation coverage (%)",
     [](const RunRecord& r) { return coverage(r, HandCodedSpace::kBodyOrientation); }},
};

const std::vector<double>& finals_of(const FinalValues& finals, const std::string& task,
                                     const std::string& variant, const Metric& m) {
  return finals.at({task, variant}).at(m.name);
}

// per variant: the median and interquartile range of every metric across replications
void append_finals_table(const std::string& task, const std::vector<std::string>& variants,
                         const RunGroups& groups, const FinalValues& finals, std::ostream& md) {
  md << "## " << task
     << "\n\n| variant | runs | task score | container score | Duty-Factor "
        "coverage (%) | Body-Orientation coverage (%) |\n|---|---|---|---|---|---|\n";
  for (const auto& v : variants) {
    md << "| " << v << " | " << groups.at({task, v}).size();
    for (const auto& m : kMetrics) {
      const auto& x = finals_of(finals, task, v, m);
      const auto iqr = interquartile_range(x);
      md << " | " << format_number(median(x), 4) << " [" << format_number(iqr[0], 3) << ", "
         << format_number(iqr[1], 3) << "]";
    }
    md << " |\n";
  }
  md << "\nMedian [25th, 75th percentile] across replications.\n\n";
}

// one metric's family: every pair of variants, Holm-Bonferroni within it; returns its size
int append_metric_tests(const std::string& task, const std::vector<std::string>& variants,
                        const Metric& m, const FinalValues& finals, std::ostream& md,
                        std::string& stats_csv) {
  std::vector<RankSumResult> tests;
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    for (std::size_t j = i + 1; j < variants.size(); ++j) {
      tests.push_back(wilcoxon_rank_sum(finals_of(finals, task, variants[i], m),
                                        finals_of(finals, task, variants[j], m)));
      pairs.emplace_back(variants[i], variants[j]);
    }
  }
  std::vector<double> p;
  for (const auto& t : tests) p.push_back(t.p);
  const auto adjusted = holm_bonferroni(p);
  for (std::size_t k = 0; k < tests.size(); ++k) {
    const auto& a = finals_of(finals, task, pairs[k].first, m);
    const auto& b = finals_of(finals, task, pairs[k].second, m);
    const bool significant = adjusted[k] < kSignificance;
    stats_csv += task + "," + m.name + "," + pairs[k].first + "," + pairs[k].second + "," +
                 std::to_string(a.size()) + "," + std::to_string(b.size()) + "," +
                 format_number(median(a)) + "," + format_number(median(b)) + "," +
                 format_number(tests[k].w) + "," + format_number(tests[k].p) + "," +
                 format_number(adjusted[k]) + "," + (significant ? "true" : "false") + "," +
                 (tests[k].exact ? "exact" : "normal") + "\n";
    md << "| " << m.label << " | " << pairs[k].first << " | " << pairs[k].second << " | "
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
        "RUDA and R-MeS have no QD fitness.\n\n";
}

FinalValues write_final_csv(const RunGroups& groups, const std::filesystem::path& folder) {
  std::string final_csv =
      "task,variant,seed,dir,task_score,container_score,coverage_duty_factor,"
      "coverage_body_orientation,archive_size\n";
  FinalValues finals;
  for (const auto& [key, g] : groups) {
    for (const RunRecord* r : g) {
      final_csv +=
          key.first + "," + key.second + "," + std::to_string(r->config.seed) + "," + r->dir;
      for (const auto& m : kMetrics) {
        const double v = m.value(*r);
        finals[key][m.name].push_back(v);
        // appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "literal" + std::string
        final_csv += ',';
        final_csv += format_number(v, 10);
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
  for (const auto& m : kMetrics) {
    comparisons += append_metric_tests(task, variants, m, finals, md, stats_csv);
  }
  md << "\n";
  return comparisons;
}

}  // namespace ruda::analysis
