#include "tasks/analysis.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "tasks/atomic_file.h"
#include "tasks/gnuplot.h"
#include "tasks/hand_coded_grids.h"
#include "tasks/run_records.h"
#include "tasks/statistics.h"
#include "tasks/table_number.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

constexpr int kThresholds = 40;  // f_min values in the coverage curves
constexpr double kSignificance = 0.05;

using Key = std::pair<std::string, std::string>;  // (task, variant)

// the share of the space's cells an archive fills at all, in percent
double coverage(const RunRecord& r, HandCodedSpace space) {
  const auto best = best_score_per_cell(space, r.archive.elites, r.elite_scores);
  return 100 * coverage_curve(best, {-std::numeric_limits<double>::infinity()})[0];
}

// the descriptors in 2-D: as they are, or their first two principal components
RowMatrix to_plane(const RowMatrix& d, bool* projected) {
  *projected = d.cols() > 2;
  if (!*projected) return d;
  const RowMatrix centred = d.rowwise() - d.colwise().mean();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig((centred.transpose() * centred).eval());
  const Eigen::MatrixXd axes = eig.eigenvectors().rightCols(2).rowwise().reverse();
  return centred * axes;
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

std::string pretty(HandCodedSpace space) {
  return space == HandCodedSpace::kDutyFactor ? "Duty-Factor" : "Body-Orientation";
}

std::string score_label(const std::string& task) {
  if (task == "forward") return "final x (m)";
  if (task == "halfroll") return "-|pitch + pi/2| (rad)";
  return "distance travelled (m)";
}

}  // namespace

AnalysisSummary analyze_runs(const std::vector<std::string>& dirs, const std::string& out) {
  if (dirs.empty()) throw std::invalid_argument("no run folders to analyse");
  std::vector<RunRecord> runs;
  for (const auto& d : dirs) runs.push_back(read_run_record(d));
  std::map<Key, std::vector<const RunRecord*>> groups;
  for (const auto& r : runs) groups[{r.config.task, r.config.variant}].push_back(&r);
  for (auto& [key, g] : groups) {
    std::sort(g.begin(), g.end(), [](auto* a, auto* b) { return a->config.seed < b->config.seed; });
  }

  const fs::path folder(out), figures = folder / "figures", data = folder / "data";
  fs::create_directories(figures);
  fs::create_directories(data);
  AnalysisSummary summary;
  summary.runs = static_cast<int>(runs.size());
  summary.groups = static_cast<int>(groups.size());
  // noenhanced: names such as duty_factor print as written
  std::string script =
      "set terminal pngcairo size 900,650 font ',11' noenhanced\nset datafile separator ','\n";
  std::vector<std::string> outputs;
  std::ostringstream md;
  md << "# Analysis of " << runs.size() << " runs\n\n"
     << "Runs grouped by task and variant; medians and interquartile ranges are across the "
        "replications (seeds) of a group. \"Fitness\" is the task's own score of each elite "
        "(forward: final x; halfroll: -|pitch + pi/2|; navigation: distance travelled), since "
        "RUDA and R-MeS have no QD fitness.\n\n";

  // final figures per run
  std::string final_csv =
      "task,variant,seed,dir,task_score,container_score,coverage_duty_factor,"
      "coverage_body_orientation,archive_size\n";
  std::map<Key, std::map<std::string, std::vector<double>>> finals;
  for (const auto& [key, g] : groups) {
    for (const RunRecord* r : g) {
      final_csv +=
          key.first + "," + key.second + "," + std::to_string(r->config.seed) + "," + r->dir;
      for (const auto& m : kMetrics) {
        const double v = m.value(*r);
        finals[key][m.name].push_back(v);
        // appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "literal" + std::string
        final_csv += ',';
        final_csv += table_number(v, 10);
      }
      final_csv += ',';
      final_csv += std::to_string(r->archive.elites.size()) + "\n";
    }
  }
  write_file_atomically((folder / "final.csv").string(), final_csv);

  std::map<std::string, std::vector<std::string>> variants_of;  // task -> variants
  for (const auto& [key, g] : groups) variants_of[key.first].push_back(key.second);

  std::string stats_csv =
      "task,metric,variant_a,variant_b,n_a,n_b,median_a,median_b,w,p,p_holm,"
      "significant,method\n";
  for (const auto& [task, variants] : variants_of) {
    md << "## " << task
       << "\n\n| variant | runs | task score | container score | Duty-Factor "
          "coverage (%) | Body-Orientation coverage (%) |\n|---|---|---|---|---|---|\n";
    for (const auto& v : variants) {
      md << "| " << v << " | " << groups[{task, v}].size();
      for (const auto& m : kMetrics) {
        const auto& x = finals[{task, v}][m.name];
        const auto iqr = interquartile_range(x);
        md << " | " << table_number(sample_median(x), 4) << " [" << table_number(iqr[0], 3) << ", "
           << table_number(iqr[1], 3) << "]";
      }
      md << " |\n";
    }
    md << "\nMedian [25th, 75th percentile] across replications.\n\n";

    // tests: every pair of variants, one family per metric, Holm-Bonferroni within it
    if (variants.size() > 1) {
      md << "Wilcoxon rank-sum tests (two-sided; exact without ties and up to 50 runs a side, "
            "otherwise the normal approximation with tie correction), Holm-Bonferroni adjusted "
            "within each metric; * significant at 0.05.\n\n| metric | a | b | median a | median b "
            "| p | p (Holm) |\n|---|---|---|---|---|---|---|\n";
      for (const auto& m : kMetrics) {
        std::vector<RankSumResult> tests;
        std::vector<std::pair<std::string, std::string>> pairs;
        for (std::size_t i = 0; i < variants.size(); ++i) {
          for (std::size_t j = i + 1; j < variants.size(); ++j) {
            tests.push_back(wilcoxon_rank_sum(finals[{task, variants[i]}][m.name],
                                              finals[{task, variants[j]}][m.name]));
            pairs.emplace_back(variants[i], variants[j]);
          }
        }
        std::vector<double> p;
        for (const auto& t : tests) p.push_back(t.p);
        const auto adjusted = holm_bonferroni(p);
        for (std::size_t k = 0; k < tests.size(); ++k) {
          const auto& a = finals[{task, pairs[k].first}][m.name];
          const auto& b = finals[{task, pairs[k].second}][m.name];
          const bool significant = adjusted[k] < kSignificance;
          stats_csv += task + "," + m.name + "," + pairs[k].first + "," + pairs[k].second + "," +
                       std::to_string(a.size()) + "," + std::to_string(b.size()) + "," +
                       table_number(sample_median(a)) + "," + table_number(sample_median(b)) + "," +
                       table_number(tests[k].w) + "," + table_number(tests[k].p) + "," +
                       table_number(adjusted[k]) + "," + (significant ? "true" : "false") + "," +
                       (tests[k].exact ? "exact" : "normal") + "\n";
          md << "| " << m.label << " | " << pairs[k].first << " | " << pairs[k].second << " | "
             << table_number(sample_median(a), 4) << " | " << table_number(sample_median(b), 4)
             << " | " << table_number(tests[k].p, 3) << " | " << table_number(adjusted[k], 3)
             << (significant ? " *" : "") << " |\n";
          ++summary.comparisons;
        }
      }
      md << "\n";
    } else {
      md << "One variant only: no comparisons.\n\n";
    }

    // Fig. 3: task and container scores over iterations
    for (const auto* which : {"task", "container"}) {
      const std::string png = (figures / ("fig3-" + task + "-" + which + "-score.png")).string();
      script += "set output " + gnuplot_quoted(output_for(png)) + "\nset title " +
                gnuplot_quoted(std::string(which) + " score over iterations, " + task +
                               "\n(median and interquartile range across replications)") +
                "\nset xlabel 'iteration'\nset ylabel " +
                gnuplot_quoted(std::string(which) == "task" ? "task score" : "container score") +
                "\nset key outside right\nset grid\nunset colorbox\nplot ";
      bool first = true;
      int colour = 1;
      for (const auto& v : variants) {
        const auto& g = groups[{task, v}];
        const std::string csv = (data / ("curves-" + task + "-" + v + ".csv")).string();
        if (std::string(which) == "task") {
          // iterations where every replication has a score (they share task_period)
          std::string text =
              "iteration,task_median,task_q25,task_q75,container_median,container_q25,container_"
              "q75\n";
          for (std::size_t k = 0; k < g.front()->score_iterations.size(); ++k) {
            std::vector<double> t, c;
            for (const RunRecord* r : g) {
              if (k < r->task_scores.size() &&
                  r->score_iterations[k] == g.front()->score_iterations[k]) {
                t.push_back(r->task_scores[k]);
                c.push_back(r->container_scores[k]);
              }
            }
            const auto ti = interquartile_range(t), ci = interquartile_range(c);
            text += std::to_string(g.front()->score_iterations[k]) + "," +
                    table_number(sample_median(t), 10) + "," + table_number(ti[0], 10) + "," +
                    table_number(ti[1], 10) + "," + table_number(sample_median(c), 10) + "," +
                    table_number(ci[0], 10) + "," + table_number(ci[1], 10) + "\n";
          }
          write_file_atomically(csv, text);
        }
        const int col = std::string(which) == "task" ? 2 : 5;
        script += std::string(first ? "" : ", ") + gnuplot_quoted(csv) +
                  " every ::1 using 1:" + std::to_string(col + 1) + ":" + std::to_string(col + 2) +
                  " with filledcurves fs transparent solid 0.2 noborder lc " +
                  std::to_string(colour) + " notitle, " + gnuplot_quoted(csv) +
                  " every ::1 using 1:" + std::to_string(col) + " with lines lw 2 lc " +
                  std::to_string(colour) + " title " + gnuplot_quoted(v);
        first = false;
        ++colour;
      }
      script += "\n";
      outputs.push_back(png);
      md << "![" << which << " score, " << task << "](figures/" << fs::path(png).filename().string()
         << ")\n\n";
    }

    // Fig. 2, 4, 5 from each group's first replication; Fig. 6 across replications
    for (const auto& v : variants) {
      const RunRecord& r = *groups[{task, v}].front();
      const auto& scores = r.elite_scores;
      bool projected = false;
      const RowMatrix plane = to_plane(r.archive.descriptors, &projected);
      const std::string csv = (data / ("archive-" + task + "-" + v + ".csv")).string();
      std::string text = "x,y,score,in_buffer\n";
      for (Eigen::Index i = 0; i < plane.rows(); ++i) {
        text += table_number(plane(i, 0), 8) + "," +
                table_number(plane.cols() > 1 ? plane(i, 1) : 0.0, 8) + "," +
                table_number(scores[i], 8) + "," + (r.archive.in_buffer[i] ? "1" : "0") + "\n";
      }
      write_file_atomically(csv, text);
      const std::string png = (figures / ("fig2-" + task + "-" + v + "-archive.png")).string();
      const std::string axis = projected ? "principal component" : "descriptor";
      script +=
          "set output " + gnuplot_quoted(output_for(png)) + "\nset title " +
          gnuplot_quoted(
              "archive of " + v + " on " + task + ", seed " + std::to_string(r.config.seed) + ": " +
              std::to_string(plane.rows()) + " elites" +
              (projected ? "\n(descriptors projected on their first two principal components)"
                         : "")) +
          "\nset xlabel " + gnuplot_quoted(axis + " 1") + "\nset ylabel " +
          gnuplot_quoted(axis + " 2") + "\nset key outside right\nset grid\nset colorbox\n" +
          "set cblabel " + gnuplot_quoted(score_label(task)) + "\nset palette rgb 33,13,10\n" +
          "plot " + gnuplot_quoted(csv) +
          " every ::1 using 1:2:3 with points pt 7 ps 0.5 lc palette title 'elites', " +
          gnuplot_quoted(csv) +
          " every ::1 using 1:($4 > 0 ? $2 : 1/0) with points pt 6 ps 1.0 lw 2 lc rgb 'orange' "
          "title 'relevance buffer'\n";
      outputs.push_back(png);
      md << "![archive, " << v << "](figures/" << fs::path(png).filename().string() << ")\n\n";

      for (HandCodedSpace space : {HandCodedSpace::kDutyFactor, HandCodedSpace::kBodyOrientation}) {
        const std::string name = space_name(space);
        const auto best = best_score_per_cell(space, r.archive.elites, scores);
        const std::string grid_csv =
            (data / ("grid-" + task + "-" + v + "-" + name + ".csv")).string();
        std::string g = "column,row,cell,best_score\n";
        for (long c = 0; c < kGridCells; ++c) {
          if (std::isnan(best[c])) continue;
          const auto p = nested_position(c);
          g += std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(c) + "," +
               table_number(best[c], 8) + "\n";
        }
        write_file_atomically(grid_csv, g);
        const std::string grid_png =
            (figures / (std::string(space == HandCodedSpace::kDutyFactor ? "fig4-" : "fig5-") +
                        task + "-" + v + "-" + name + ".png"))
                .string();
        const std::string dims = space == HandCodedSpace::kDutyFactor
                                     ? "legs 1-2 outer, 3-4 middle, 5-6 inner"
                                     : "roll above/below outer, pitch middle, yaw inner";
        script += "set output " + gnuplot_quoted(output_for(grid_png)) +
                  "\nset size ratio -1\nset title " +
                  gnuplot_quoted(pretty(space) + " grid of " + v + " on " + task + ", seed " +
                                 std::to_string(r.config.seed) +
                                 "\n(5^6 cells drawn as nested 5 x 5 grids: " + dims + ")") +
                  "\nset xlabel 'nested levels of dimensions 1, 3, 5'\nset ylabel 'nested levels "
                  "of dimensions 2, 4, 6'\n" +
                  "set xrange [-0.5:124.5]\nset yrange [-0.5:124.5]\nunset grid\nset xtics 25\nset "
                  "ytics 25\n" +
                  "set cblabel " + gnuplot_quoted("best " + score_label(task)) + "\n" +
                  "unset arrow\nset for [i=1:24] arrow from i*5-0.5, graph 0 to i*5-0.5, graph 1 "
                  "nohead lc rgb '#dddddd' lw 0.5 back\n" +
                  "set for [i=1:24] arrow from graph 0, first i*5-0.5 to graph 1, first i*5-0.5 "
                  "nohead lc rgb '#dddddd' lw 0.5 back\n" +
                  "set for [i=1:4] arrow from i*25-0.5, graph 0 to i*25-0.5, graph 1 nohead lc rgb "
                  "'black' lw 1.5 front\n" +
                  "set for [i=1:4] arrow from graph 0, first i*25-0.5 to graph 1, first i*25-0.5 "
                  "nohead lc rgb 'black' lw 1.5 front\n" +
                  "plot " + gnuplot_quoted(grid_csv) +
                  " every ::1 using 1:2:(0.5):(0.5):4 with boxxyerror fs solid 1.0 noborder lc "
                  "palette notitle\n" +
                  "unset arrow\nset size noratio\nset autoscale\nset xtics autofreq\nset ytics "
                  "autofreq\n";
        outputs.push_back(grid_png);
        md << "![" << name << " grid, " << v << "](figures/"
           << fs::path(grid_png).filename().string() << ")\n\n";
      }
    }

    // Fig. 6: coverage given a minimum fitness, per space, one curve per variant
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& v : variants) {
      for (const RunRecord* r : groups[{task, v}]) {
        for (double s : r->elite_scores) {
          lo = std::min(lo, s);
          hi = std::max(hi, s);
        }
      }
    }
    std::vector<double> thresholds;
    for (int k = 0; k < kThresholds; ++k)
      thresholds.push_back(lo + (hi - lo) * k / (kThresholds - 1));
    for (HandCodedSpace space : {HandCodedSpace::kDutyFactor, HandCodedSpace::kBodyOrientation}) {
      const std::string name = space_name(space);
      const std::string png = (figures / ("fig6-" + task + "-" + name + "-coverage.png")).string();
      script += "set output " + gnuplot_quoted(output_for(png)) + "\nset title " +
                gnuplot_quoted(pretty(space) + " coverage given a minimum fitness, " + task +
                               "\n(median and interquartile range across replications)") +
                "\nset xlabel " + gnuplot_quoted("minimum fitness: " + score_label(task)) +
                "\nset ylabel 'share of the 15625 cells (%)'\nset key outside right\nset "
                "grid\nunset colorbox\nplot ";
      int colour = 1;
      for (const auto& v : variants) {
        std::vector<std::vector<double>> curves;
        for (const RunRecord* r : groups[{task, v}]) {
          curves.push_back(coverage_curve(
              best_score_per_cell(space, r->archive.elites, r->elite_scores), thresholds));
        }
        const std::string csv =
            (data / ("coverage-" + task + "-" + v + "-" + name + ".csv")).string();
        std::string text = "min_fitness,coverage_median,coverage_q25,coverage_q75\n";
        for (int k = 0; k < kThresholds; ++k) {
          std::vector<double> c;
          for (const auto& curve : curves) c.push_back(100 * curve[k]);
          const auto iqr = interquartile_range(c);
          text += table_number(thresholds[k], 10) + "," + table_number(sample_median(c), 10) + "," +
                  table_number(iqr[0], 10) + "," + table_number(iqr[1], 10) + "\n";
        }
        write_file_atomically(csv, text);
        script += std::string(colour == 1 ? "" : ", ") + gnuplot_quoted(csv) +
                  " every ::1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc " +
                  std::to_string(colour) + " notitle, " + gnuplot_quoted(csv) +
                  " every ::1 using 1:2 with lines lw 2 lc " + std::to_string(colour) + " title " +
                  gnuplot_quoted(v);
        ++colour;
      }
      script += "\n";
      outputs.push_back(png);
      md << "![" << name << " coverage, " << task << "](figures/"
         << fs::path(png).filename().string() << ")\n\n";
    }
  }
  write_file_atomically((folder / "stats.csv").string(), stats_csv);
  run_gnuplot(script, (folder / ".figures.gp").string(), outputs);
  summary.figures = static_cast<int>(outputs.size());
  summary.report = (folder / "report.md").string();
  write_file_atomically(summary.report, md.str());
  return summary;
}

}  // namespace ruda
