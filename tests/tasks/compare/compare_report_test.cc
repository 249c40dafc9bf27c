#include "tasks/compare/compare_report.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "engine/util/kolmogorov_smirnov.h"
#include "engine/util/number_format.h"
#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

namespace fs = std::filesystem;

using testing::fresh_folder;
using testing::read_all;

// a valid result ending at (x, y) with every leg on the floor `duty` of the time
EvaluationResult result_at(std::int64_t index, double x, double y, double duty) {
  EvaluationResult r;
  r.index = index;
  r.final_pose.x = r.final_pose_initial.x = x;
  r.final_pose.y = r.final_pose_initial.y = y;
  r.final_pose.z = 0.1;
  r.duty_factor.fill(duty);
  for (int t = 0; t < kSamples; ++t) {
    r.streams[12 * kSamples + t] = x * (t + 1) / kSamples;  // torso x along the way
    r.streams[13 * kSamples + t] = y * (t + 1) / kSamples;
  }
  r.max_joint_speed = 3 + x;
  r.max_joint_torque = 1.5;
  r.steps = 1500;
  return r;
}

TimestepComparison timestep(double dt, double mujoco_steps, double dart_steps) {
  TimestepComparison t;
  t.timestep = dt;
  t.mujoco = {result_at(0, 0.5, 0.25, 0.5), result_at(1, -1.0, 0.5, 0.75),
              result_at(2, 0.25, -0.5, 0.25)};
  t.dart = {result_at(0, 0.75, 0.25, 0.5), result_at(1, -1.0, 1.0, 0.5),
            result_at(2, 0.25, -0.5, 0.25)};
  t.stats = compare_sets(t.mujoco, t.dart);
  t.speed = {mujoco_steps, dart_steps, mujoco_steps / 1500, dart_steps / 1500};
  ReferenceCase fall{"free fall", "z after 0.5 s",         "m", 0.7737, 0.7736, 0.7735, 0.001,
                     true,        "against z0 - g t^2 / 2"};
  ReferenceCase servo{
      "servo in the air",    "largest joint-angle gap", "rad", std::nan(""), 0.0, 0.02, 0.01, false,
      "the engines compared"};
  t.reference = {fall, servo};
  return t;
}

CompareReport report() {
  CompareReport r;
  r.source = "3 random controllers (seed 4)";
  r.controllers = 3;
  r.collision = "ode";
  r.floor = "plane";
  r.threads = 2;
  r.timesteps = {timestep(0.002, 30000, 7500), timestep(0.001, 24000, 4000)};
  return r;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream s(text);
  for (std::string line; std::getline(s, line);) lines.push_back(line);
  return lines;
}

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

TEST(CompareReportTest, WritesEveryFileAndNothingElse) {
  const fs::path dir = fresh_folder("compare-report");
  write_compare_outputs(dir.string(), report());
  // no temporaries, no script or gnuplot log
  EXPECT_EQ(names_in(dir),
            (std::set<std::string>{"compare.json", "compare.md", "controllers-dt0.001.csv",
                                   "controllers-dt0.002.csv", "distributions.csv",
                                   "final-distance-dt0.001.png", "final-distance-dt0.002.png",
                                   "final-positions-dt0.001.png", "final-positions-dt0.002.png",
                                   "reference.csv", "speed.csv"}));
  for (const char* png : {"final-distance-dt0.001.png", "final-distance-dt0.002.png",
                          "final-positions-dt0.001.png", "final-positions-dt0.002.png"}) {
    EXPECT_EQ(read_all(dir / png).rfind("\x89PNG\r\n", 0), 0u) << png;
  }
  fs::remove_all(dir);
}

// DART failing every controller, and then MuJoCo too: the plots with nothing to show are left out
// (gnuplot refuses an empty range), everything else is written, the summary included
TEST(CompareReportTest, PlotsWithNoValidControllersAreLeftOut) {
  const fs::path dir = fresh_folder("compare-report-invalid");
  CompareReport r = report();
  for (auto& d : r.timesteps[0].dart) d.status = Status::kNumericalFailure;
  for (auto& t : r.timesteps) {
    if (&t != &r.timesteps[0]) {
      for (auto& m : t.mujoco) m.status = Status::kNumericalFailure;
      for (auto& d : t.dart) d.status = Status::kNumericalFailure;
    }
    t.stats = compare_sets(t.mujoco, t.dart);
  }
  write_compare_outputs(dir.string(), r);
  const std::set<std::string> names = names_in(dir);
  EXPECT_TRUE(names.count("final-positions-dt0.002.png"));  // MuJoCo's positions alone
  EXPECT_FALSE(names.count("final-distance-dt0.002.png"));
  EXPECT_FALSE(names.count("final-positions-dt0.001.png"));
  EXPECT_FALSE(names.count("final-distance-dt0.001.png"));
  EXPECT_TRUE(names.count("compare.md"));
  const std::string md = read_all(dir / "compare.md");
  EXPECT_NE(md.find("no controller ran validly on DART: no distance plot"), std::string::npos);
  EXPECT_NE(md.find("no controller ran validly: no plots"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CompareReportTest, TheTablesHoldTheNumbersGiven) {
  const fs::path dir = fresh_folder("compare-tables");
  const CompareReport r = report();
  write_compare_outputs(dir.string(), r);

  EXPECT_EQ(read_all(dir / "speed.csv"),
            "timestep,mujoco_steps_per_s,dart_steps_per_s,ratio,mujoco_evals_per_s,"
            "dart_evals_per_s\n"
            "0.002,30000,7500,4,20,5\n"
            "0.001,24000,4000,6,16,2.66667\n");

  const auto reference = lines_of(read_all(dir / "reference.csv"));
  ASSERT_EQ(reference.size(), 5u);  // header and two cases per timestep
  EXPECT_EQ(reference[0], "timestep,name,quantity,unit,expected,mujoco,dart,tolerance,passes");
  EXPECT_EQ(reference[1], "0.002,free fall,z after 0.5 s,m,0.7737,0.7736,0.7735,0.001,true");
  // no known answer: an empty cell
  EXPECT_EQ(reference[2], "0.002,servo in the air,largest joint-angle gap,rad,,0,0.02,0.01,false");

  const auto distributions = lines_of(read_all(dir / "distributions.csv"));
  ASSERT_EQ(distributions.size(), 5u);  // both engines at both timesteps
  const Distribution& a = r.timesteps[0].stats.a;
  EXPECT_EQ(distributions[1], "0.002,mujoco,3," + format_number(a.mean_x) + "," +
                                  format_number(a.mean_y) + "," + format_number(a.std_x) + "," +
                                  format_number(a.std_y) + "," + format_number(a.mean_distance) +
                                  "," + format_number(a.mean_duty) + ",0,3.5,1.5," +
                                  std::to_string(a.cells[0]) + "," + std::to_string(a.cells[1]) +
                                  "," + std::to_string(a.cells[2]));
  EXPECT_EQ(distributions[2].rfind("0.002,dart,3,", 0), 0u) << distributions[2];
  EXPECT_EQ(distributions[3].rfind("0.001,mujoco,3,", 0), 0u) << distributions[3];

  // one row per controller: MuJoCo's and DART's final positions and their differences
  const auto controllers = lines_of(read_all(dir / "controllers-dt0.002.csv"));
  ASSERT_EQ(controllers.size(), 4u);
  EXPECT_EQ(controllers[1].rfind("0,valid,valid,0.5,0.25,0,0.75,0.25,0,0.25,0,0,0.25,", 0), 0u)
      << controllers[1];
  EXPECT_EQ(controllers[2].rfind("1,valid,valid,-1,0.5,0,-1,1,0,0,0.5,0,0.5,", 0), 0u)
      << controllers[2];
  EXPECT_EQ(controllers[3].rfind("2,valid,valid,0.25,-0.5,0,0.25,-0.5,0,0,0,0,0,0,", 0), 0u)
      << controllers[3];
  fs::remove_all(dir);
}

TEST(CompareReportTest, TheJsonHoldsTheOptionsTheSpeedAndTheReferenceCases) {
  const fs::path dir = fresh_folder("compare-json");
  const CompareReport r = report();
  write_compare_outputs(dir.string(), r);
  const auto j = nlohmann::json::parse(read_all(dir / "compare.json"));
  EXPECT_EQ(j["source"], r.source);
  EXPECT_EQ(j["controllers"], 3);
  EXPECT_EQ(j["collision"], "ode");
  EXPECT_EQ(j["floor"], "plane");
  EXPECT_EQ(j["threads"], 2);
  ASSERT_EQ(j["timesteps"].size(), 2u);
  const auto& t = j["timesteps"][1];
  EXPECT_DOUBLE_EQ(t["timestep"].get<double>(), 0.001);
  EXPECT_DOUBLE_EQ(t["speed"]["mujoco_steps_per_s"].get<double>(), 24000);
  EXPECT_DOUBLE_EQ(t["speed"]["dart_steps_per_s"].get<double>(), 4000);
  EXPECT_DOUBLE_EQ(t["speed"]["mujoco_over_dart"].get<double>(), 6);
  EXPECT_DOUBLE_EQ(t["comparison"]["median_final_distance"].get<double>(),
                   r.timesteps[1].stats.median_final_distance);
  EXPECT_DOUBLE_EQ(t["comparison"]["median_final_distance"].get<double>(), 0.25);
  // how sure the figures are: the KS p-values, the critical value for 3 against 3 and the
  // paired distance ratio's interval
  const auto& stats = r.timesteps[1].stats;
  EXPECT_DOUBLE_EQ(t["comparison"]["ks_final_y_p"].get<double>(), stats.overlap.ks_final_y_p);
  EXPECT_DOUBLE_EQ(t["comparison"]["ks_critical_5pct"].get<double>(), ks_critical_value(3, 3));
  EXPECT_EQ(t["comparison"]["distance_ratio"]["controllers"], 3);
  EXPECT_DOUBLE_EQ(t["comparison"]["distance_ratio"]["ratio"].get<double>(), stats.distance.ratio);
  ASSERT_EQ(t["comparison"]["distance_ratio"]["ci95"].size(), 2u);
  EXPECT_DOUBLE_EQ(t["comparison"]["distance_ratio"]["ci95"][0].get<double>(), stats.distance.lo);
  ASSERT_EQ(t["reference_cases"].size(), 2u);
  EXPECT_EQ(t["reference_cases"][0]["name"], "free fall");
  EXPECT_TRUE(t["reference_cases"][1]["expected"].is_null());  // NaN: no known answer
  EXPECT_EQ(t["reference_cases"][1]["passes"], false);
  fs::remove_all(dir);
}

TEST(CompareReportTest, TheMarkdownIsTheSummary) {
  const fs::path dir = fresh_folder("compare-md");
  const CompareReport r = report();
  write_compare_outputs(dir.string(), r);
  const std::string md = read_all(dir / "compare.md");
  EXPECT_EQ(md, compare_summary(r));
  EXPECT_NE(
      md.find("3 controllers (3 random controllers (seed 4)), DART collision detector ode on a "
              "plane floor"),
      std::string::npos);
  EXPECT_NE(md.find("## timestep 0.002 s"), std::string::npos);
  EXPECT_NE(md.find("## timestep 0.001 s"), std::string::npos);
  EXPECT_NE(md.find("- valid: MuJoCo 3, DART 3 of 3"), std::string::npos);
  const auto& stats = r.timesteps[0].stats;
  EXPECT_NE(md.find("(MuJoCo/DART " + format_number(stats.distance.ratio, 3) + ", 95 % CI " +
                    format_number(stats.distance.lo, 3) + "-" +
                    format_number(stats.distance.hi, 3) + " over 3 controllers valid on both)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("final x " + format_number(stats.overlap.ks_final_x, 3) + " (p " +
                    format_number(stats.overlap.ks_final_x_p, 2) + ")"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("; 5 % critical value 1.11\n"), std::string::npos) << md;
  EXPECT_NE(md.find("speed: MuJoCo 3e+04 steps/s (20 evals/s), DART 7500 steps/s (5 evals/s): "
                    "MuJoCo/DART 4\n"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("  - free fall (z after 0.5 s): expected 0.7737, MuJoCo 0.7736, DART 0.7735 m "
                    "-> pass (against z0 - g t^2 / 2)"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("  - servo in the air (largest joint-angle gap): MuJoCo 0, DART 0.02 rad -> "
                    "FAIL (the engines compared)"),
            std::string::npos)
      << md;
  fs::remove_all(dir);
}

TEST(CompareReportTest, AFolderThatDoesNotExistIsAnErrorNamingTheFile) {
  const fs::path dir = fresh_folder("compare-missing") / "not-made";
  try {
    write_compare_outputs(dir.string(), report());
    ADD_FAILURE() << "wrote into a folder that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + dir.string() + "/"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir));
  fs::remove_all(dir.parent_path());
}

}  // namespace
}  // namespace ruda
