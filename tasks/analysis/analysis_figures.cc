// The analysis's figures: one gnuplot script, and the data files it plots (analysis_parts.h).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/util/atomic_file.h"
#include "engine/util/number_format.h"
#include "tasks/analysis/analysis_parts.h"
#include "tasks/analysis/gnuplot.h"
#include "tasks/analysis/run_metrics.h"
#include "tasks/analysis/statistics.h"
#include "tasks/hexapod/hand_coded_grids.h"
#include "tasks/hexapod/hexapod_qd_metrics.h"
#include "tasks/run/run_folder.h"

namespace ruda::analysis {
namespace {

namespace fs = std::filesystem;

constexpr int kThresholds = 40;      // f_min values in the coverage curves
constexpr int kQdCurvePoints = 500;  // iterations at most in a QD-metric curve
// the figures' terminal (the QD metrics' panels use a larger one, then set this back);
// noenhanced: names such as duty_factor print as written
constexpr const char* kTerminal = "set terminal pngcairo size 900,650 font ',11' noenhanced\n";

constexpr HandCodedSpace kSpaces[] = {HandCodedSpace::kDutyFactor,
                                      HandCodedSpace::kBodyOrientation};

// the descriptors in 2-D: as they are, or on their first two principal components; `also`
// (the buffer's descriptors) goes through the same projection
struct Plane {
  RowMatrix points, also;
  bool projected = false;
};
Plane to_plane(const RowMatrix& d, const RowMatrix& also) {
  Plane p;
  p.projected = d.cols() > 2;
  if (!p.projected) {
    p.points = d;
    p.also = also;
    return p;
  }
  const Eigen::RowVectorXd mean = d.colwise().mean();
  const RowMatrix centred = d.rowwise() - mean;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig((centred.transpose() * centred).eval());
  const Eigen::MatrixXd axes = eig.eigenvectors().rightCols(2).rowwise().reverse();
  p.points = centred * axes;
  if (also.rows() > 0) p.also = (also.rowwise() - mean) * axes;
  return p;
}

std::string pretty(HandCodedSpace space) {
  return space == HandCodedSpace::kDutyFactor ? "Duty-Factor" : "Body-Orientation";
}

std::string score_label(const std::string& task) {
  if (task == "forward") return "final x (m)";
  if (task == "halfroll") return "-|pitch + pi/2| (rad)";
  return "distance travelled (m)";
}

// the fitness of the diversity figures (grids, coverage): navigation's is the orientation error
std::string diversity_label(const std::string& task) {
  return diversity_fitness(task) == EliteFitness::kOrientation
             ? "orientation error of a circular trajectory (rad)"
             : score_label(task);
}

// md's link to a figure
void link_figure(std::ostream& md, const std::string& caption, const std::string& png) {
  md << "![" << caption << "](figures/" << fs::path(png).filename().string() << ")\n\n";
}

// a group's task and container score medians and quartiles per iteration, at the iterations
// where every replication has a score (they share task_period)
std::string score_curves_csv(const std::vector<const RunRecord*>& g) {
  std::string text =
      "iteration,task_median,task_q25,task_q75,container_median,container_q25,container_"
      "q75\n";
  for (std::size_t k = 0; k < g.front()->score_iterations.size(); ++k) {
    std::vector<double> t, c;
    for (const RunRecord* r : g) {
      if (k < r->task_scores.size() && r->score_iterations[k] == g.front()->score_iterations[k]) {
        t.push_back(r->task_scores[k]);
        c.push_back(r->container_scores[k]);
      }
    }
    const auto ti = interquartile_range(t), ci = interquartile_range(c);
    text += std::to_string(g.front()->score_iterations[k]) + "," + format_number(median(t), 10) +
            "," + format_number(ti[0], 10) + "," + format_number(ti[1], 10) + "," +
            format_number(median(c), 10) + "," + format_number(ci[0], 10) + "," +
            format_number(ci[1], 10) + "\n";
  }
  return text;
}

// Fig. 3: the task's or the container's score over iterations, one curve per variant; the
// curves' data files are written with the task score's figure, which comes first
void append_score_figure(const std::string& task, const std::string& which,
                         const std::vector<std::string>& variants, const RunGroups& groups,
                         FigureScript& f, std::ostream& md) {
  const std::string png = (f.figures / ("fig3-" + task + "-" + which + "-score.png")).string();
  f.script += "set output " + gnuplot_quoted(output_for(png)) + "\nset title " +
              gnuplot_quoted(which + " score over iterations, " + task +
                             "\n(median and interquartile range across replications)") +
              "\nset xlabel 'iteration'\nset ylabel " +
              gnuplot_quoted(which == "task" ? "task score" : "container score") +
              "\nset key outside right\nset grid\nunset colorbox\nplot ";
  bool first = true;
  int colour = 1;
  for (const auto& v : variants) {
    const std::string csv = (f.data / ("curves-" + task + "-" + v + ".csv")).string();
    if (which == "task") write_file_atomically(csv, score_curves_csv(groups.at({task, v})));
    const int col = which == "task" ? 2 : 5;
    f.script += std::string(first ? "" : ", ") + gnuplot_quoted(csv) +
                " every ::1 using 1:" + std::to_string(col + 1) + ":" + std::to_string(col + 2) +
                " with filledcurves fs transparent solid 0.2 noborder lc " +
                std::to_string(colour) + " notitle, " + gnuplot_quoted(csv) +
                " every ::1 using 1:" + std::to_string(col) + " with lines lw 2 lc " +
                std::to_string(colour) + " title " + gnuplot_quoted(v);
    first = false;
    ++colour;
  }
  f.script += "\n";
  f.outputs.push_back(png);
  link_figure(md, which + " score, " + task, png);
}

// a group's standard QD metrics (progress.csv's kQdMetricColumns) over iterations: median and
// quartiles across the replications that have them, at the iterations every one of those
// reached, thinned to kQdCurvePoints evenly (the last kept); "" when no replication has them
std::string qd_curves_csv(const std::vector<const RunRecord*>& group) {
  std::vector<const RunRecord*> g;
  for (const RunRecord* r : group) {
    if (!r->qd_iterations.empty()) g.push_back(r);
  }
  if (g.empty()) return "";
  std::string text = "iteration";
  for (const char* c : kQdMetricColumns) {
    text += std::string(",") + c + "_median," + c + "_q25," + c + "_q75";
  }
  text += "\n";
  std::size_t n = g.front()->qd_iterations.size();
  for (const RunRecord* r : g) n = std::min(n, r->qd_iterations.size());
  const std::size_t stride = (n + kQdCurvePoints - 1) / kQdCurvePoints;
  for (std::size_t k = 0; k < n; ++k) {
    if (k % stride != 0 && k + 1 != n) continue;
    text += std::to_string(g.front()->qd_iterations[k]);
    for (const char* c : kQdMetricColumns) {
      std::vector<double> v;
      for (const RunRecord* r : g) {
        const double x = r->qd_curves.at(c)[k];
        if (!std::isnan(x)) v.push_back(x);
      }
      const auto iqr = interquartile_range(v);
      // piece by piece: gcc 12 warns falsely (-Wrestrict) on "literal" + std::string
      for (double x : {median(v), iqr[0], iqr[1]}) {
        text += ',';
        text += format_number(x, 10);
      }
    }
    text += "\n";
  }
  return text;
}

// the standard QD metrics over iterations, one panel per metric and one curve per variant with
// its interquartile band; nothing for a task none of whose runs has them (older run folders)
void append_qd_metrics_figure(const std::string& task, const std::vector<std::string>& variants,
                              const RunGroups& groups, FigureScript& f, std::ostream& md) {
  std::vector<std::pair<std::string, std::string>> curves;  // variant, data file
  for (const auto& v : variants) {
    const std::string text = qd_curves_csv(groups.at({task, v}));
    if (text.empty()) continue;
    const std::string csv = (f.data / ("qd-curves-" + task + "-" + v + ".csv")).string();
    write_file_atomically(csv, text);
    curves.emplace_back(v, csv);
  }
  if (curves.empty()) {
    md << "No QD-metric curves for " << task << ": its runs' " << RunFolder::kProgress
       << " predate the columns.\n\n";
    return;
  }
  const std::string offset = format_number(qd_score_offset(parse_task(task)), 4);
  const std::string fitness = qd_fitness_unit(task);
  const std::string ylabels[] = {"QD-score, Duty-Factor grid (offset " + offset + ")",
                                 "coverage, Duty-Factor grid (% of 15625 cells)",
                                 "QD-score, Body-Orientation grid (offset " + offset + ")",
                                 "coverage, Body-Orientation grid (% of 15625 cells)",
                                 "max fitness: " + fitness,
                                 "mean fitness: " + fitness};
  const std::string png = (f.figures / ("qd-metrics-" + task + ".png")).string();
  f.script += "set terminal pngcairo size 1500,900 font ',10' noenhanced\nset output " +
              gnuplot_quoted(output_for(png)) + "\nset multiplot layout 2,3 title " +
              gnuplot_quoted("standard QD metrics over iterations, " + task +
                             " (median and interquartile range across replications)") +
              "\nset grid\nunset colorbox\nset xlabel 'iteration'\n";
  for (std::size_t m = 0; m < kQdMetricColumns.size(); ++m) {
    const int col = 2 + 3 * static_cast<int>(m);  // median; q25 and q75 follow
    f.script += "set title " + gnuplot_quoted(kQdMetricColumns[m]) + "\nset ylabel " +
                gnuplot_quoted(ylabels[m]) + "\n" +
                (m == 0 ? "set key inside top left\n" : "unset key\n") + "plot ";
    int colour = 1;
    for (const auto& [v, csv] : curves) {
      f.script += std::string(colour == 1 ? "" : ", ") + gnuplot_quoted(csv) +
                  " every ::1 using 1:" + std::to_string(col + 1) + ":" + std::to_string(col + 2) +
                  " with filledcurves fs transparent solid 0.2 noborder lc " +
                  std::to_string(colour) + " notitle, " + gnuplot_quoted(csv) +
                  " every ::1 using 1:" + std::to_string(col) + " with lines lw 2 lc " +
                  std::to_string(colour) + " title " + gnuplot_quoted(v);
      ++colour;
    }
    f.script += "\n";
  }
  f.script += std::string("unset multiplot\n") + kTerminal;
  f.outputs.push_back(png);
  link_figure(md, "standard QD metrics, " + task, png);
}

// Fig. 2: a replication's archive in the plane, coloured by score, the relevance buffer ringed
void append_archive_figure(const std::string& task, const std::string& v, const RunRecord& r,
                           FigureScript& f, std::ostream& md) {
  const auto& scores = r.elite_scores;
  const Plane p = to_plane(r.archive.descriptors, r.archive.buffer_descriptors);
  const bool projected = p.projected;
  const RowMatrix& plane = p.points;
  const std::string csv = (f.data / ("archive-" + task + "-" + v + ".csv")).string();
  std::string text = "x,y,score,in_buffer\n";
  for (Eigen::Index i = 0; i < plane.rows(); ++i) {
    text += format_number(plane(i, 0), 8) + "," +
            format_number(plane.cols() > 1 ? plane(i, 1) : 0.0, 8) + "," +
            format_number(scores[i], 8) + "," + (r.archive.in_buffer[i] ? "1" : "0") + "\n";
  }
  write_file_atomically(csv, text);
  // the buffer at its own descriptors: members the archive has since lost are drawn too
  const std::string buffer_csv = (f.data / ("buffer-" + task + "-" + v + ".csv")).string();
  std::string buffer_text = "x,y\n";
  for (Eigen::Index i = 0; i < p.also.rows(); ++i) {
    buffer_text += format_number(p.also(i, 0), 8) + "," +
                   format_number(p.also.cols() > 1 ? p.also(i, 1) : 0.0, 8) + "\n";
  }
  write_file_atomically(buffer_csv, buffer_text);
  const std::string png = (f.figures / ("fig2-" + task + "-" + v + "-archive.png")).string();
  const std::string axis = projected ? "principal component" : "descriptor";
  f.script +=
      "set output " + gnuplot_quoted(output_for(png)) + "\nset title " +
      gnuplot_quoted(
          "archive of " + v + " on " + task + ", seed " + std::to_string(r.config.seed) + ": " +
          std::to_string(plane.rows()) + " elites" +
          (projected ? "\n(descriptors projected on their first two principal components)" : "")) +
      "\nset xlabel " + gnuplot_quoted(axis + " 1") + "\nset ylabel " +
      gnuplot_quoted(axis + " 2") + "\nset key outside right\nset grid\nset colorbox\n" +
      "set cblabel " + gnuplot_quoted(score_label(task)) + "\nset palette rgb 33,13,10\n" +
      "plot " + gnuplot_quoted(csv) +
      " every ::1 using 1:2:3 with points pt 7 ps 0.5 lc palette title 'elites'" +
      (p.also.rows() > 0
           ? ", " + gnuplot_quoted(buffer_csv) +
                 " every ::1 using 1:2 with points pt 6 ps 1.0 lw 2 lc rgb 'orange' title "
                 "'relevance buffer (" +
                 std::to_string(p.also.rows()) + ")'"
           : std::string()) +
      "\n";
  f.outputs.push_back(png);
  link_figure(md, "archive, " + v, png);
}

// the gnuplot commands of a grid figure: the 5^6 cells as nested 5 x 5 grids, best score per cell
std::string grid_plot(const std::string& png, const std::string& title, const std::string& task,
                      const std::string& grid_csv) {
  const std::string label = diversity_label(task);
  return "set output " + gnuplot_quoted(output_for(png)) + "\nset size ratio -1\nset title " +
         gnuplot_quoted(title) +
         "\nset xlabel 'nested levels of dimensions 1, 3, 5'\nset ylabel 'nested levels "
         "of dimensions 2, 4, 6'\n" +
         "set xrange [-0.5:124.5]\nset yrange [-0.5:124.5]\nunset grid\nset xtics 25\nset "
         "ytics 25\n" +
         "set cblabel " + gnuplot_quoted("best " + label) + "\n" +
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
}

// Figs. 4, 5: a replication's best score in each cell of a hand-coded space
void append_grid_figure(const std::string& task, const std::string& v, const RunRecord& r,
                        HandCodedSpace space, FigureScript& f, std::ostream& md) {
  const std::string name = space_name(space);
  const auto best =
      best_score_per_cell(space, r.archive.elites, elite_fitness(r, diversity_fitness(task)));
  const std::string grid_csv = (f.data / ("grid-" + task + "-" + v + "-" + name + ".csv")).string();
  std::string g = "column,row,cell,best_score\n";
  for (long c = 0; c < kGridCells; ++c) {
    if (std::isnan(best[c])) continue;
    const auto p = nested_position(c);
    g += std::to_string(p[0]) + "," + std::to_string(p[1]) + "," + std::to_string(c) + "," +
         format_number(best[c], 8) + "\n";
  }
  write_file_atomically(grid_csv, g);
  const std::string grid_png =
      (f.figures / (std::string(space == HandCodedSpace::kDutyFactor ? "fig4-" : "fig5-") + task +
                    "-" + v + "-" + name + ".png"))
          .string();
  const std::string dims = space == HandCodedSpace::kDutyFactor
                               ? "legs 1-2 outer, 3-4 middle, 5-6 inner"
                               : "roll above/below outer, pitch middle, yaw inner";
  f.script += grid_plot(grid_png,
                        pretty(space) + " grid of " + v + " on " + task + ", seed " +
                            std::to_string(r.config.seed) +
                            "\n(5^6 cells drawn as nested 5 x 5 grids: " + dims + ")",
                        task, grid_csv);
  f.outputs.push_back(grid_png);
  link_figure(md, name + " grid, " + v, grid_png);
}

// the minimum fitnesses of Fig. 6: evenly from the lowest to the highest score of the task's runs
std::vector<double> fitness_thresholds(const std::string& task,
                                       const std::vector<std::string>& variants,
                                       const RunGroups& groups) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& v : variants) {
    for (const RunRecord* r : groups.at({task, v})) {
      for (double s : elite_fitness(*r, diversity_fitness(task))) {
        lo = std::min(lo, s);
        hi = std::max(hi, s);
      }
    }
  }
  std::vector<double> thresholds;
  for (int k = 0; k < kThresholds; ++k)
    thresholds.push_back(lo + (hi - lo) * k / (kThresholds - 1));
  return thresholds;
}

// a group's coverage of the space at every threshold: median and quartiles across replications
std::string coverage_csv(const std::vector<const RunRecord*>& g, HandCodedSpace space,
                         EliteFitness fitness, const std::vector<double>& thresholds) {
  std::vector<std::vector<double>> curves;
  for (const RunRecord* r : g) {
    curves.push_back(coverage_curve(
        best_score_per_cell(space, r->archive.elites, elite_fitness(*r, fitness)), thresholds));
  }
  std::string text = "min_fitness,coverage_median,coverage_q25,coverage_q75\n";
  for (int k = 0; k < kThresholds; ++k) {
    std::vector<double> c;
    for (const auto& curve : curves) c.push_back(100 * curve[k]);
    const auto iqr = interquartile_range(c);
    text += format_number(thresholds[k], 10) + "," + format_number(median(c), 10) + "," +
            format_number(iqr[0], 10) + "," + format_number(iqr[1], 10) + "\n";
  }
  return text;
}

// Fig. 6: coverage of a space given a minimum fitness, one curve per variant
void append_coverage_figure(const std::string& task, const std::vector<std::string>& variants,
                            const RunGroups& groups, HandCodedSpace space,
                            const std::vector<double>& thresholds, FigureScript& f,
                            std::ostream& md) {
  const std::string name = space_name(space);
  const std::string png = (f.figures / ("fig6-" + task + "-" + name + "-coverage.png")).string();
  f.script += "set output " + gnuplot_quoted(output_for(png)) + "\nset title " +
              gnuplot_quoted(pretty(space) + " coverage given a minimum fitness, " + task +
                             "\n(median and interquartile range across replications)") +
              "\nset xlabel " + gnuplot_quoted("minimum fitness: " + diversity_label(task)) +
              "\nset ylabel 'share of the 15625 cells (%)'\nset key outside right\nset "
              "grid\nunset colorbox\nplot ";
  int colour = 1;
  for (const auto& v : variants) {
    const std::string csv =
        (f.data / ("coverage-" + task + "-" + v + "-" + name + ".csv")).string();
    write_file_atomically(
        csv, coverage_csv(groups.at({task, v}), space, diversity_fitness(task), thresholds));
    f.script += std::string(colour == 1 ? "" : ", ") + gnuplot_quoted(csv) +
                " every ::1 using 1:3:4 with filledcurves fs transparent solid 0.2 noborder lc " +
                std::to_string(colour) + " notitle, " + gnuplot_quoted(csv) +
                " every ::1 using 1:2 with lines lw 2 lc " + std::to_string(colour) + " title " +
                gnuplot_quoted(v);
    ++colour;
  }
  f.script += "\n";
  f.outputs.push_back(png);
  link_figure(md, name + " coverage, " + task, png);
}

}  // namespace

FigureScript start_figure_script(const fs::path& folder) {
  FigureScript f;
  f.figures = folder / "figures";
  f.data = folder / "data";
  fs::create_directories(f.figures);
  fs::create_directories(f.data);
  f.script = std::string(kTerminal) + "set datafile separator ','\n";
  return f;
}

void append_task_figures(const std::string& task, const std::vector<std::string>& variants,
                         const RunGroups& groups, FigureScript& figures, std::ostream& md) {
  for (const char* which : {"task", "container"}) {
    append_score_figure(task, which, variants, groups, figures, md);
  }
  append_qd_metrics_figure(task, variants, groups, figures, md);
  // Figs. 2, 4, 5 from each group's first replication; Fig. 6 across replications
  for (const auto& v : variants) {
    const RunRecord& r = *groups.at({task, v}).front();
    append_archive_figure(task, v, r, figures, md);
    for (HandCodedSpace space : kSpaces) append_grid_figure(task, v, r, space, figures, md);
  }
  const std::vector<double> thresholds = fitness_thresholds(task, variants, groups);
  for (HandCodedSpace space : kSpaces) {
    append_coverage_figure(task, variants, groups, space, thresholds, figures, md);
  }
}

}  // namespace ruda::analysis
