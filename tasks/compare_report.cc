#include "tasks/compare_report.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>

#include "engine/mujoco_model.h"
#include "tasks/atomic_file.h"
#include "tasks/gnuplot.h"
#include "tasks/table_number.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

std::string dt_label(double dt) { return "dt" + table_number(dt, 6); }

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
        << table_number(pose(a, a.final_pose.x)) << ',' << table_number(pose(a, a.final_pose.y))
        << ',' << table_number(pose(a, a.final_pose.yaw)) << ','
        << table_number(pose(b, b.final_pose.x)) << ',' << table_number(pose(b, b.final_pose.y))
        << ',' << table_number(pose(b, b.final_pose.yaw)) << ',';
    if (c.both_valid) {
      row << table_number(c.dx) << ',' << table_number(c.dy) << ',' << table_number(c.dyaw) << ','
          << table_number(c.final_distance) << ',' << table_number(c.trajectory_rms) << ',';
    } else {
      row << ",,,,,";
    }
    row << table_number(duty(a)) << ',' << table_number(duty(b)) << ','
        << (c.both_valid ? table_number(c.duty_difference) : "") << ',' << c.same_cell[0] << ','
        << c.same_cell[1] << ',' << c.same_cell[2] << ',' << table_number(a.max_joint_speed) << ','
        << table_number(b.max_joint_speed) << ',' << table_number(a.max_joint_torque) << ','
        << table_number(b.max_joint_torque) << '\n';
    csv += row.str();
  }
  return csv;
}

}  // namespace

std::string compare_summary(const CompareReport& r) {
  std::ostringstream s;
  s << "# MuJoCo vs DART\n\n"
    << r.controllers << " controllers (" << r.source << "), DART collision detector " << r.collision
    << ", " << r.threads << " threads, MuJoCo " << mujoco_version() << ", DART 6.12\n";
  for (const auto& t : r.timesteps) {
    const auto& c = t.stats;
    s << "\n## timestep " << table_number(t.timestep) << " s\n\n"
      << "- valid: MuJoCo " << c.a.valid << ", DART " << c.b.valid << " of " << r.controllers
      << "\n"
      << "- per controller (medians): final position " << table_number(c.median_final_distance, 3)
      << " m apart, torso trajectory RMS " << table_number(c.median_trajectory_rms, 3)
      << " m, duty factor " << table_number(c.median_duty_difference, 3) << " apart\n"
      << "- same grid cell: navigation " << table_number(100 * c.same_cell_fraction[0], 3)
      << " %, forward " << table_number(100 * c.same_cell_fraction[1], 3) << " %, halfroll "
      << table_number(100 * c.same_cell_fraction[2], 3) << " %\n"
      << "- over the set: mean distance travelled MuJoCo " << table_number(c.a.mean_distance, 3)
      << " m, DART " << table_number(c.b.mean_distance, 3) << " m; mean duty factor "
      << table_number(c.a.mean_duty, 3) << " vs " << table_number(c.b.mean_duty, 3)
      << "; KS statistic final x " << table_number(c.overlap.ks_final_x, 3) << ", y "
      << table_number(c.overlap.ks_final_y, 3) << ", duty " << table_number(c.overlap.ks_duty, 3)
      << "\n"
      << "- servos: largest joint speed MuJoCo " << table_number(c.a.max_joint_speed, 3)
      << " rad/s, DART " << table_number(c.b.max_joint_speed, 3)
      << " rad/s; largest actuator force MuJoCo " << table_number(c.a.max_joint_torque, 3)
      << " N·m, DART " << table_number(c.b.max_joint_torque, 3) << " N·m\n"
      << "- navigation grid (50 x 50): MuJoCo fills " << c.a.cells[0] << " cells, DART "
      << c.b.cells[0] << ", overlap (Jaccard) " << table_number(c.overlap.cell_jaccard[0], 3)
      << "\n"
      << "- speed: MuJoCo " << table_number(t.speed.mujoco_steps_per_s, 4) << " steps/s ("
      << table_number(t.speed.mujoco_evals_per_s, 4) << " evals/s), DART "
      << table_number(t.speed.dart_steps_per_s, 4) << " steps/s ("
      << table_number(t.speed.dart_evals_per_s, 4) << " evals/s): MuJoCo/DART "
      << table_number(t.speed.ratio(), 3) << "\n"
      << "- reference cases:\n";
    for (const auto& rc : t.reference) {
      s << "  - " << rc.name << " (" << rc.quantity
        << "): " << (std::isnan(rc.expected) ? "" : "expected " + table_number(rc.expected) + ", ")
        << "MuJoCo " << table_number(rc.mujoco) << ", DART " << table_number(rc.dart) << " "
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

  nlohmann::json j = {{"source", r.source},
                      {"controllers", r.controllers},
                      {"collision", r.collision},
                      {"threads", r.threads},
                      {"mujoco_version", mujoco_version()},
                      {"dart_version", "6.12"},
                      {"timesteps", nlohmann::json::array()}};
  std::string distributions =
      "timestep,engine,valid,mean_x,mean_y,std_x,std_y,mean_distance,mean_duty,"
      "max_joint_speed,max_joint_torque,cells_navigation,cells_forward,cells_halfroll\n";
  std::string speed =
      "timestep,mujoco_steps_per_s,dart_steps_per_s,ratio,mujoco_evals_per_s,dart_evals_per_s\n";
  std::string reference = "timestep,name,quantity,unit,expected,mujoco,dart,tolerance,passes\n";
  std::string script = "set terminal pngcairo size 900,700\nset datafile separator ','\n";
  std::vector<std::string> plots;
  for (const auto& t : r.timesteps) {
    const std::string label = dt_label(t.timestep);
    nlohmann::json refs = nlohmann::json::array();
    for (const auto& c : t.reference) {
      refs.push_back(to_json(c));
      reference += table_number(t.timestep) + "," + c.name + "," + c.quantity + "," + c.unit + "," +
                   table_number(c.expected) + "," + table_number(c.mujoco) + "," +
                   table_number(c.dart) + "," + table_number(c.tolerance) + "," +
                   (c.passes ? "true" : "false") + "\n";
    }
    j["timesteps"].push_back({{"timestep", t.timestep},
                              {"comparison", to_json(t.stats)},
                              {"speed",
                               {{"mujoco_steps_per_s", t.speed.mujoco_steps_per_s},
                                {"dart_steps_per_s", t.speed.dart_steps_per_s},
                                {"mujoco_evals_per_s", t.speed.mujoco_evals_per_s},
                                {"dart_evals_per_s", t.speed.dart_evals_per_s},
                                {"mujoco_over_dart", t.speed.ratio()}}},
                              {"reference_cases", refs}});
    using Named = std::pair<const char*, const Distribution*>;
    for (const auto& [engine, d] :
         std::initializer_list<Named>{{"mujoco", &t.stats.a}, {"dart", &t.stats.b}}) {
      distributions += table_number(t.timestep) + "," + engine + "," + std::to_string(d->valid) +
                       "," + table_number(d->mean_x) + "," + table_number(d->mean_y) + "," +
                       table_number(d->std_x) + "," + table_number(d->std_y) + "," +
                       table_number(d->mean_distance) + "," + table_number(d->mean_duty) + "," +
                       table_number(d->max_joint_speed) + "," + table_number(d->max_joint_torque) +
                       "," + std::to_string(d->cells[0]) + "," + std::to_string(d->cells[1]) + "," +
                       std::to_string(d->cells[2]) + "\n";
    }
    speed += table_number(t.timestep) + "," + table_number(t.speed.mujoco_steps_per_s) + "," +
             table_number(t.speed.dart_steps_per_s) + "," + table_number(t.speed.ratio()) + "," +
             table_number(t.speed.mujoco_evals_per_s) + "," +
             table_number(t.speed.dart_evals_per_s) + "\n";
    put("controllers-" + label + ".csv", controllers_csv(t));

    // the plots, written under temporary names and renamed once gnuplot succeeds
    const std::string data = (folder / ("controllers-" + label + ".csv")).string();
    const std::string positions = (folder / ("final-positions-" + label + ".png")).string();
    const std::string distance = (folder / ("final-distance-" + label + ".png")).string();
    const int valid = t.stats.a.valid && t.stats.b.valid
                          ? std::max(1, std::min(t.stats.a.valid, t.stats.b.valid))
                          : 1;
    script += "set output " + gnuplot_quoted(output_for(positions)) +
              "\nset title 'final torso positions, " + std::to_string(r.controllers) +
              " controllers, dt " + table_number(t.timestep) +
              " s'\nset xlabel 'x (m)'\nset ylabel 'y (m)'\nset size ratio -1\nset grid\n" +
              "plot '" + data + "' every ::1 using 4:5 with points pt 7 ps 0.7 title 'MuJoCo', '" +
              data + "' every ::1 using 7:8 with points pt 6 ps 0.9 title 'DART'\n" +
              "set output " + gnuplot_quoted(output_for(distance)) + "\nset size noratio\n" +
              "set title 'per-controller distance between the engines'' final positions'\n" +
              "set xlabel 'distance (m)'\nset ylabel 'fraction of controllers'\n" + "plot '" +
              data + "' every ::1 using 13:(1.0/" + std::to_string(valid) +
              ") smooth cumulative with lines lw 2 title 'CDF'\n";
    plots.push_back(positions);
    plots.push_back(distance);
  }
  put("compare.json", j.dump(2) + "\n");
  put("distributions.csv", distributions);
  put("speed.csv", speed);
  put("reference.csv", reference);

  run_gnuplot(script, (folder / ".plots.gp").string(), plots);
  put("compare.md", compare_summary(r));
}

}  // namespace ruda
