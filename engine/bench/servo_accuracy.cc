#include "engine/bench/servo_accuracy.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "engine/episode.h"
#include "engine/float_mode.h"
#include "engine/mujoco_model.h"
#include "engine/mujoco_simulator.h"
#include "engine/util/elapsed.h"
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

}  // namespace ruda
