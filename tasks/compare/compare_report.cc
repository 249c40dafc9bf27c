#include "tasks/compare/compare_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "engine/mujoco_model.h"
#include "engine/util/atomic_file.h"
#include "engine/util/number_format.h"
#include "tasks/analysis/gnuplot.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

std::string dt_label(double dt) { return "dt" + format_number(dt, 6); }

std::string controllers_csv(const TimestepComparison& t) {
  std::string csv =
      "index,mujoco_status,dart_status,mujoco_x,mujoco_y,mujoco_yaw,dart_x,dart_y,dart_yaw,"
      "dx,dy,dyaw,final_distance,trajectory_rms,mujoco_duty,dart_duty,duty_difference,"
      "same_cell_navigation,same_cell_forward,same_cell_halfroll,mujoco_max_joint_speed,"
      "dart_max_joint_speed,mujoco_max_joint_torque,dart_max_joint_torque\n";
  for (std::size_t i = 0; i < t.mujoco.size(); ++i) {
    const auto& a = t.mujoco[i];
    const auto& b = t.dart[i];
    const auto& c = t.stats.controllers[i];
    auto duty = [](const EvaluationResult& r) {
      double s = 0;
      for (double d : r.duty_factor) s += d;
      return r.valid() ? s / kLegs : NAN;
    };
    auto pose = [](const EvaluationResult& r, double v) { return r.valid() ? v : NAN; };
    std::ostringstream row;
    row << i << ',' << status_name(a.status) << ',' << status_name(b.status) << ','
        << format_number(pose(a, a.final_pose.x)) << ',' << format_number(pose(a, a.final_pose.y))
        << ',' << format_number(pose(a, a.final_pose.yaw)) << ','
        << format_number(pose(b, b.final_pose.x)) << ',' << format_number(pose(b, b.final_pose.y))
        << ',' << format_number(pose(b, b.final_pose.yaw)) << ',';
    if (c.both_valid) {
      row << format_number(c.dx) << ',' << format_number(c.dy) << ',' << format_number(c.dyaw)
          << ',' << format_number(c.final_distance) << ',' << format_number(c.trajectory_rms)
          << ',';
    } else {
      row << ",,,,,";
    }
    row << format_number(duty(a)) << ',' << format_number(duty(b)) << ','
        << (c.both_valid ? format_number(c.duty_difference) : "") << ',' << c.same_cell[0] << ','
        << c.same_cell[1] << ',' << c.same_cell[2] << ',' << format_number(a.max_joint_speed) << ','
        << format_number(b.max_joint_speed) << ',' << format_number(a.max_joint_torque) << ','
        << format_number(b.max_joint_torque) << '\n';
    csv += row.str();
  }
  return csv;
}

// the timestep's entry in compare.json
nlohmann::json timestep_json(const TimestepComparison& t) {
  nlohmann::json refs = nlohmann::json::array();
  for (const auto& c : t.reference) refs.push_back(to_json(c));
  nlohmann::json entry = {{"timestep", t.timestep},
                          {"comparison", to_json(t.stats)},
                          {"speed",
                           {{"mujoco_steps_per_s", t.speed.mujoco_steps_per_s},
                            {"dart_steps_per_s", t.speed.dart_steps_per_s},
                            {"mujoco_evals_per_s", t.speed.mujoco_evals_per_s},
                            {"dart_evals_per_s", t.speed.dart_evals_per_s},
                            {"mujoco_over_dart", t.speed.ratio()}}},
                          {"reference_cases", refs}};
  return entry;
}

// reference.csv's rows of one timestep: a known-answer case each
std::string reference_rows(const TimestepComparison& t) {
  std::string rows;
  for (const auto& c : t.reference) {
    rows += format_number(t.timestep) + "," + c.name + "," + c.quantity + "," + c.unit + "," +
            format_number(c.expected) + "," + format_number(c.mujoco) + "," +
            format_number(c.dart) + "," + format_number(c.tolerance) + "," +
            (c.passes ? "true" : "false") + "\n";
  }
  return rows;
}

// "0.18 (p 0.003)": a KS statistic and its p-value, to two significant digits
std::string ks_with_p(double statistic, double p) {
  return format_number(statistic, 3) + " (p " + format_number(p, 2) + ")";
}

// distributions.csv's rows of one timestep: an engine each
std::string distribution_rows(const TimestepComparison& t) {
  std::string rows;
  using Named = std::pair<const char*, const Distribution*>;
  for (const auto& [engine, d] :
       std::initializer_list<Named>{{"mujoco", &t.stats.a}, {"dart", &t.stats.b}}) {
    rows += format_number(t.timestep) + "," + engine + "," + std::to_string(d->valid) + "," +
            format_number(d->mean_x) + "," + format_number(d->mean_y) + "," +
            format_number(d->std_x) + "," + format_number(d->std_y) + "," +
            format_number(d->mean_distance) + "," + format_number(d->mean_duty) + "," +
            format_number(d->airborne) + "," + format_number(d->max_joint_speed) + "," +
            format_number(d->max_joint_torque) + "," + std::to_string(d->cells[0]) + "," +
            std::to_string(d->cells[1]) + "," + std::to_string(d->cells[2]) + "\n";
  }
  return rows;
}

// speed.csv's row of one timestep
std::string speed_row(const TimestepComparison& t) {
  return format_number(t.timestep) + "," + format_number(t.speed.mujoco_steps_per_s) + "," +
         format_number(t.speed.dart_steps_per_s) + "," + format_number(t.speed.ratio()) + "," +
         format_number(t.speed.mujoco_evals_per_s) + "," + format_number(t.speed.dart_evals_per_s) +
         "\n";
}

int both_valid_count(const SetComparison& stats) {
  int n = 0;
  for (const auto& c : stats.controllers) n += c.both_valid ? 1 : 0;
  return n;
}

// compare.md's line on the plots timestep_plots leaves out; empty when none is
std::string plots_left_out(const SetComparison& stats) {
  if (both_valid_count(stats) > 0) return "";
  if (stats.a.valid == 0 && stats.b.valid == 0) return "- no controller ran validly: no plots\n";
  if (stats.a.valid == 0 || stats.b.valid == 0) {
    return std::string("- no controller ran validly on ") +
           (stats.a.valid == 0 ? "MuJoCo" : "DART") +
           ": no distance plot, and the positions plot shows the other engine's only\n";
  }
  return "- no controller ran validly on both engines: no distance plot\n";
}

// the gnuplot commands of one timestep's plots, from its controllers csv (data): the final
// positions of the controllers each engine ran validly, and the CDF of the per-controller distance
// between the engines over those valid on both. A plot with nothing to show is left out (gnuplot
// refuses an empty range); plots lists the ones written
std::string timestep_plots(const std::string& data, const std::string& positions,
                           const std::string& distance, std::size_t controllers,
                           const TimestepComparison& t, std::vector<std::string>& plots) {
  const int both_valid = both_valid_count(t.stats);
  const std::string source = gnuplot_quoted(data);
  std::string series;
  if (t.stats.a.valid > 0)
    series = source + " every ::1 using 4:5 with points pt 7 ps 0.7 title 'MuJoCo'";
  if (t.stats.b.valid > 0) {
    series += (series.empty() ? "" : ", ") + source +
              " every ::1 using 7:8 with points pt 6 ps 0.9 title 'DART'";
  }
  std::string script;
  if (!series.empty()) {
    script += "set output " + gnuplot_quoted(output_for(positions)) +
              "\nset title 'final torso positions, " + std::to_string(controllers) +
              " controllers, dt " + format_number(t.timestep) +
              " s'\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\nset grid\nplot " +
              series + "\n";
    plots.push_back(positions);
  }
  if (both_valid > 0) {
    script += "set output " + gnuplot_quoted(output_for(distance)) + "\nset size noratio\n" +
              "set title 'per-controller distance between the engines'' final positions'\n" +
              "set xlabel 'distance (m)'\nset ylabel 'fraction of controllers'\nset grid\nplot " +
              source + " every ::1 using 13:(1.0/" + std::to_string(both_valid) +
              ") smooth cumulative with lines lw 2 title 'CDF'\n";
    plots.push_back(distance);
  }
  return script;
}

}  // namespace

std::string compare_summary(const CompareReport& r) {
  std::ostringstream s;
  s << "# MuJoCo vs DART\n\n"
    << r.controllers << " controllers (" << r.source << "), DART collision detector " << r.collision
    << " on a " << r.floor << " floor, " << r.threads << " threads, MuJoCo " << mujoco_version()
    << ", DART 6.12\n";
  for (const auto& t : r.timesteps) {
    const auto& c = t.stats;
    s << "\n## timestep " << format_number(t.timestep) << " s\n\n"
      << "- valid: MuJoCo " << c.a.valid << ", DART " << c.b.valid << " of " << r.controllers
      << "\n"
      << plots_left_out(c) << "- per controller (medians): final position "
      << format_number(c.median_final_distance, 3) << " m apart, torso trajectory RMS "
      << format_number(c.median_trajectory_rms, 3) << " m, duty factor "
      << format_number(c.median_duty_difference, 3) << " apart\n"
      << "- same grid cell: navigation " << format_number(100 * c.same_cell_fraction[0], 3)
      << " %, forward " << format_number(100 * c.same_cell_fraction[1], 3) << " %, halfroll "
      << format_number(100 * c.same_cell_fraction[2], 3) << " %\n"
      << "- over the set: mean distance travelled MuJoCo " << format_number(c.a.mean_distance, 3)
      << " m, DART " << format_number(c.b.mean_distance, 3) << " m (MuJoCo/DART "
      << format_number(c.distance.ratio, 3) << ", 95 % CI " << format_number(c.distance.lo, 3)
      << "-" << format_number(c.distance.hi, 3) << " over " << c.distance.controllers
      << " controllers valid on both); mean duty factor " << format_number(c.a.mean_duty, 3)
      << " vs " << format_number(c.b.mean_duty, 3) << "; airborne share of steps "
      << format_number(c.a.airborne, 3) << " vs " << format_number(c.b.airborne, 3) << "\n"
      << "- Kolmogorov-Smirnov statistic (p-value): final x "
      << ks_with_p(c.overlap.ks_final_x, c.overlap.ks_final_x_p) << ", y "
      << ks_with_p(c.overlap.ks_final_y, c.overlap.ks_final_y_p) << ", duty factor "
      << ks_with_p(c.overlap.ks_duty, c.overlap.ks_duty_p) << "; 5 % critical value "
      << format_number(c.overlap.ks_critical, 3) << "\n"
      << "- servos: largest joint speed MuJoCo " << format_number(c.a.max_joint_speed, 3)
      << " rad/s, DART " << format_number(c.b.max_joint_speed, 3)
      << " rad/s; largest actuator force MuJoCo " << format_number(c.a.max_joint_torque, 3)
      << " N·m, DART " << format_number(c.b.max_joint_torque, 3) << " N·m\n"
      << "- navigation grid (50 x 50): MuJoCo fills " << c.a.cells[0] << " cells, DART "
      << c.b.cells[0] << ", overlap (Jaccard) " << format_number(c.overlap.cell_jaccard[0], 3)
      << "\n"
      << "- speed: MuJoCo " << format_number(t.speed.mujoco_steps_per_s, 4) << " steps/s ("
      << format_number(t.speed.mujoco_evals_per_s, 4) << " evals/s), DART "
      << format_number(t.speed.dart_steps_per_s, 4) << " steps/s ("
      << format_number(t.speed.dart_evals_per_s, 4) << " evals/s): MuJoCo/DART "
      << format_number(t.speed.ratio(), 3) << "\n"
      << "- reference cases:\n";
    for (const auto& rc : t.reference) {
      s << "  - " << rc.name << " (" << rc.quantity
        << "): " << (std::isnan(rc.expected) ? "" : "expected " + format_number(rc.expected) + ", ")
        << "MuJoCo " << format_number(rc.mujoco) << ", DART " << format_number(rc.dart) << " "
        << rc.unit << " -> " << (rc.passes ? "pass" : "FAIL") << " (" << rc.note << ")\n";
    }
  }
  return s.str();
}

void write_compare_outputs(const std::string& dir, const CompareReport& r) {
  const fs::path folder(dir);
  auto put = [&](const std::string& name, const std::string& text) {
    write_file_atomically((folder / name).string(), text);
  };

  nlohmann::json j = {{"source", r.source},       {"controllers", r.controllers},
                      {"collision", r.collision}, {"floor", r.floor},
                      {"threads", r.threads},     {"mujoco_version", mujoco_version()},
                      {"dart_version", "6.12"},   {"timesteps", nlohmann::json::array()}};
  std::string distributions =
      "timestep,engine,valid,mean_x,mean_y,std_x,std_y,mean_distance,mean_duty,airborne,"
      "max_joint_speed,max_joint_torque,cells_navigation,cells_forward,cells_halfroll\n";
  std::string speed =
      "timestep,mujoco_steps_per_s,dart_steps_per_s,ratio,mujoco_evals_per_s,dart_evals_per_s\n";
  std::string reference = "timestep,name,quantity,unit,expected,mujoco,dart,tolerance,passes\n";
  std::string script = "set terminal pngcairo size 900,700\nset datafile separator ','\n";
  std::vector<std::string> plots;
  for (const auto& t : r.timesteps) {
    const std::string label = dt_label(t.timestep);
    reference += reference_rows(t);
    j["timesteps"].push_back(timestep_json(t));
    distributions += distribution_rows(t);
    speed += speed_row(t);
    put("controllers-" + label + ".csv", controllers_csv(t));

    // the plots, written under temporary names and renamed once gnuplot succeeds
    const std::string data = (folder / ("controllers-" + label + ".csv")).string();
    const std::string positions = (folder / ("final-positions-" + label + ".png")).string();
    const std::string distance = (folder / ("final-distance-" + label + ".png")).string();
    script += timestep_plots(data, positions, distance, r.controllers, t, plots);
  }
  put("compare.json", j.dump(2) + "\n");
  put("distributions.csv", distributions);
  put("speed.csv", speed);
  put("reference.csv", reference);

  run_gnuplot(script, (folder / ".plots.gp").string(), plots);
  put("compare.md", compare_summary(r));
}

}  // namespace ruda
