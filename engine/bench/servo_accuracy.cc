#include "engine/bench/servo_accuracy.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

#include "engine/episode.h"
#include "engine/float_mode.h"
#include "engine/mujoco_model.h"
#include "engine/mujoco_simulator.h"
#include "engine/util/elapsed.h"
#include "engine/util/kolmogorov_smirnov.h"
#include "engine/util/quantiles.h"

namespace ruda {
namespace {

// one episode's servo figures, summed in input order afterwards (whatever thread ran it)
struct EpisodeServo {
  double max_force = 0, max_command = 0, max_speed = 0, tracking_sum = 0, tracking_max = 0;
  long tracked = 0, servo_steps = 0;
  std::vector<float> tracking;  // each tracked servo-step's error, for the quantile
};

// the MuJoCo simulator, watched: each step's commands before it, the servos after it
class WatchedSimulator final : public EpisodeSimulator {
 public:
  WatchedSimulator(const mjModel* m, const EpisodePlan& plan, mjData* d, EpisodeServo& out)
      : plan_(plan), d_(d), sim_(m, plan, d), out_(out) {}
  void reset() override { sim_.reset(); }
  void prepare() override { sim_.prepare(); }
  void step() override {
    const ServoParameters& s = plan_.servo;
    double command[kServos];
    for (int k = 0; k < kServos; ++k)
      command[k] = std::clamp(d_->ctrl[s.actuator[k]], s.velocity_lo[k], s.velocity_hi[k]);
    sim_.step();
    for (int k = 0; k < kServos; ++k) {
      const double force = d_->actuator_force[s.actuator[k]], v = d_->qvel[s.qvel[k]];
      out_.max_force = std::max(out_.max_force, std::fabs(force));
      out_.max_command = std::max(out_.max_command, std::fabs(command[k]));
      out_.max_speed = std::max(out_.max_speed, std::fabs(v));
      ++out_.servo_steps;
      if (std::fabs(force) < 0.999 * std::max(s.force_hi[k], -s.force_lo[k])) {
        const double e = std::fabs(v - command[k]);
        out_.tracking_sum += e;
        out_.tracking_max = std::max(out_.tracking_max, e);
        out_.tracking.push_back(static_cast<float>(e));
        ++out_.tracked;
      }
    }
  }
  int nq() const override { return sim_.nq(); }
  const double* qpos() const override { return sim_.qpos(); }
  const double* qvel() const override { return sim_.qvel(); }
  double* ctrl() override { return sim_.ctrl(); }
  double time() const override { return sim_.time(); }
  int contacts(std::array<bool, kLegs>& touching) const override { return sim_.contacts(touching); }
  double actuator_force(int a) const override { return sim_.actuator_force(a); }
  Status trouble(std::string* reason) const override { return sim_.trouble(reason); }
  const ServoWorkspace& servo() const { return sim_.servo(); }

 private:
  const EpisodePlan& plan_;
  mjData* d_;
  MujocoSimulator sim_;
  EpisodeServo& out_;
};

// the servo's figures, written once for the JSON and the table: key, label, printf format,
// the table's scale (100 for a share shown in %), the value
struct ServoFigure {
  const char* key;
  const char* label;
  const char* format;
  double scale;
  double (*value)(const ServoAccuracy&);
};
const ServoFigure kServoFigures[] = {
    {"max_force", "largest force (N·m)", "%.4f", 1,
     [](const ServoAccuracy& a) { return a.max_force; }},
    {"max_command", "largest command (rad/s)", "%.4f", 1,
     [](const ServoAccuracy& a) { return a.max_command; }},
    {"unsaturated_share", "servo-steps within the effort", "%.2f %%", 100,
     [](const ServoAccuracy& a) { return a.unsaturated_share; }},
    {"tracking_mean", "tracking error, mean (rad/s)", "%.2e", 1,
     [](const ServoAccuracy& a) { return a.tracking_mean; }},
    {"tracking_p99", "tracking error, 99th percentile", "%.2e", 1,
     [](const ServoAccuracy& a) { return a.tracking_p99; }},
    {"tracking_max", "tracking error, largest", "%.2e", 1,
     [](const ServoAccuracy& a) { return a.tracking_max; }},
    {"backdriven_share", "steps with a joint back-driven past 5 rad/s", "%.2f %%", 100,
     [](const ServoAccuracy& a) { return a.backdriven_share; }},
    {"max_joint_speed", "largest joint speed (rad/s)", "%.3f", 1,
     [](const ServoAccuracy& a) { return a.max_joint_speed; }},
    {"solver_iterations_per_step", "solver iterations per step", "%.2f", 1,
     [](const ServoAccuracy& a) { return a.solver_iterations; }},
    {"steps_per_s", "steps/s", "%.0f", 1, [](const ServoAccuracy& a) { return a.steps_per_s; }},
    {"final_x_median", "final x, median (m)", "%.3f", 1,
     [](const ServoAccuracy& a) { return median(a.final_x); }},
    {"mean_duty_median", "mean duty factor, median", "%.3f", 1,
     [](const ServoAccuracy& a) { return median(a.mean_duty); }},
};

// where the episodes end, compared between the two models by KS
const std::pair<const char*, std::vector<double> ServoAccuracy::*> kServoEnds[] = {
    {"final_x", &ServoAccuracy::final_x},
    {"final_y", &ServoAccuracy::final_y},
    {"final_yaw", &ServoAccuracy::final_yaw},
    {"mean_duty", &ServoAccuracy::mean_duty}};

// the KS statistics of where the episodes end, first row against second (none for one row)
std::vector<double> ends_ks(const ServoComparison& c) {
  std::vector<double> ks;
  if (c.rows.size() < 2) return ks;
  for (const auto& [key, field] : kServoEnds)
    ks.push_back(ks_statistic(c.rows[0].*field, c.rows[1].*field));
  return ks;
}

// printf into a string
template <typename... Args>
std::string formatted(const char* format, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, format, args...);
  return buffer;
}

}  // namespace

ServoAccuracy measure_servo_accuracy(const mjModel* m, const std::vector<Genome>& genomes,
                                     int threads) {
  const EpisodePlan plan = make_episode_plan(m);
  const std::size_t n = genomes.size();
  std::vector<EpisodeServo> servo(n);
  std::vector<EvaluationResult> results(n);
  std::vector<long> backdriven(n, 0), iterations(n, 0);
  threads = threads > 0 ? threads : omp_get_num_procs();
  std::vector<DataPtr> data;
  for (int t = 0; t < threads; ++t) data.push_back(make_data(m));
  const auto start = std::chrono::steady_clock::now();
#pragma omp parallel for num_threads(threads) schedule(dynamic)
  for (std::size_t i = 0; i < n; ++i) {
    FlushSubnormals float_mode;
    WatchedSimulator sim(m, plan, data[omp_get_thread_num()].get(), servo[i]);
    results[i] = run_episode(sim, plan, genomes[i], static_cast<std::int64_t>(i));
    backdriven[i] = sim.servo().backdriven_steps;
    iterations[i] = sim.servo().solver_iterations;
  }
  const double wall = seconds_since(start);

  ServoAccuracy a;
  a.episodes = static_cast<long>(n);
  double tracking_sum = 0;
  long tracked = 0, servo_steps = 0, backdriven_steps = 0, solver_iterations = 0;
  std::vector<double> errors;
  for (std::size_t i = 0; i < n; ++i) {
    const EpisodeServo& e = servo[i];
    a.steps += results[i].steps;
    a.max_force = std::max(a.max_force, e.max_force);
    a.max_command = std::max(a.max_command, e.max_command);
    a.max_joint_speed = std::max(a.max_joint_speed, e.max_speed);
    a.tracking_max = std::max(a.tracking_max, e.tracking_max);
    tracking_sum += e.tracking_sum;
    tracked += e.tracked;
    servo_steps += e.servo_steps;
    backdriven_steps += backdriven[i];
    solver_iterations += iterations[i];
    errors.insert(errors.end(), e.tracking.begin(), e.tracking.end());
    const EvaluationResult& r = results[i];
    a.final_x.push_back(r.final_pose.x);
    a.final_y.push_back(r.final_pose.y);
    a.final_yaw.push_back(r.final_pose.yaw);
    double duty = 0;
    for (double d : r.duty_factor) duty += d;
    a.mean_duty.push_back(duty / kLegs);
  }
  a.tracking_mean = tracked ? tracking_sum / tracked : 0;
  a.tracking_p99 = errors.empty() ? 0 : quantile(errors, 0.99);
  a.unsaturated_share = servo_steps ? static_cast<double>(tracked) / servo_steps : 0;
  a.backdriven_share = a.steps ? static_cast<double>(backdriven_steps) / a.steps : 0;
  a.solver_iterations = a.steps ? static_cast<double>(solver_iterations) / a.steps : 0;
  a.steps_per_s = a.steps / std::max(wall, 1e-9);
  return a;
}

void to_json(nlohmann::json& j, const ServoComparison& c) {
  j = {{"controllers", c.controllers}, {"episodes", c.rows.empty() ? 0 : c.rows[0].episodes}};
  const char* names[] = {"model", "against"};
  for (std::size_t i = 0; i < c.rows.size() && i < 2; ++i) {
    nlohmann::json figures = {{"file", c.models[i]}, {"steps", c.rows[i].steps}};
    for (const auto& f : kServoFigures) figures[f.key] = f.value(c.rows[i]);
    j[names[i]] = figures;
  }
  const std::vector<double> ks = ends_ks(c);
  for (std::size_t k = 0; k < ks.size(); ++k) j["ks"][kServoEnds[k].first] = ks[k];
}

std::string servo_comparison_table(const ServoComparison& c) {
  std::string t = "servo accuracy on ";
  t += c.controllers;
  t += formatted(" (%ld episodes)\n| |", c.rows.empty() ? 0L : c.rows[0].episodes);
  for (const auto& m : c.models) {
    t += " ";
    t += m;
    t += " |";
  }
  t += "\n|---|";
  for (std::size_t i = 0; i < c.models.size(); ++i) t += "---|";
  t += "\n";
  for (const auto& f : kServoFigures) {
    t += "| ";
    t += f.label;
    t += " |";
    for (const auto& r : c.rows) {
      t += " ";
      t += formatted(f.format, f.scale * f.value(r));
      t += " |";
    }
    t += "\n";
  }
  const std::vector<double> ks = ends_ks(c);
  if (!ks.empty()) {
    t += "KS, the same controllers on the two models:";
    for (std::size_t k = 0; k < ks.size(); ++k)
      t += formatted("%s %s %.3f", k ? "," : "", kServoEnds[k].first, ks[k]);
    t += "\n";
  }
  return t;
}

}  // namespace ruda
