#include "engine/episode.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/controller.h"
#include "engine/float_mode.h"
#include "engine/mujoco_model.h"
#include "engine/mujoco_simulator.h"
#include "engine/orientation.h"
#include "engine/servo.h"

namespace ruda {
namespace {

constexpr double kOrientationThreshold = 0.005 * std::numbers::pi;

// the number of steps of length dt in period, or 0 when dt does not divide it (or the count
// does not fit an int: a zero or tiny timestep gives inf or 1e300 steps)
int steps_in(double period, double dt) {
  double n = period / dt;
  double rounded = std::round(n);
  if (!std::isfinite(rounded) || rounded < 1 || rounded > 1e9) return 0;
  if (std::abs(n - rounded) > 1e-6 * rounded) return 0;
  return static_cast<int>(rounded);
}

// maps a network output in (-1, 1) onto [lo, hi]
double to_range(double y, double lo, double hi) { return lo + 0.5 * (y + 1.0) * (hi - lo); }

// the network's joint targets at a control tick, in servo slot order: the controller's angles
// (alpha, beta, beta) times the joints' signs (hexapod.h)
void update_targets(const EpisodePlan& plan, std::span<const double> genome,
                    const EpisodeSimulator& sim, std::array<double, kServos>& targets) {
  const HexapodLayout& h = plan.layout;
  ControllerInputs in;
  read_controller_inputs(plan, sim.qpos(), sim.qvel(), in.data());
  ControllerOutputs y = controller_forward(genome, in);
  for (int l = 0; l < kLegs; ++l) {
    const double alpha = to_range(y[2 * l], h.hip_range_lo[l], h.hip_range_hi[l]);
    const double beta = to_range(y[2 * l + 1], h.knee_range_lo[l], h.knee_range_hi[l]);
    targets[3 * l] = h.joint_sign[0] * alpha;
    targets[3 * l + 1] = h.joint_sign[1] * beta;
    targets[3 * l + 2] = h.joint_sign[2] * beta;
  }
}

// the torso's position and the paper's angles (orientation.h)
Pose torso_pose(const HexapodLayout& h, const double* qpos) {
  const double* q = qpos + h.root_qpos;
  const TorsoAngles a = torso_angles(q + 3);
  return {q[0], q[1], q[2], a.roll, a.pitch, a.yaw, a.up_z};
}

}  // namespace

EpisodePlan make_episode_plan(const mjModel* m, double timestep) {
  EpisodePlan plan;
  plan.timestep = timestep > 0 ? timestep : m->opt.timestep;
  if (!std::isfinite(plan.timestep) || plan.timestep <= 0) {
    throw MujocoError("timestep " + std::to_string(plan.timestep) +
                      " s is not a positive number (<option timestep>)");
  }
  plan.total_steps = steps_in(kEpisodeSeconds, plan.timestep);
  plan.control_every = steps_in(1.0 / kControlHz, plan.timestep);
  plan.record_every = steps_in(1.0 / kRecordHz, plan.timestep);
  if (!plan.total_steps || !plan.control_every || !plan.record_every ||
      plan.total_steps != kSamples * plan.record_every) {
    throw MujocoError("timestep " + std::to_string(plan.timestep) +
                      " s does not divide the 0.02 s control period and the 0.1 s record period");
  }
  plan.layout = find_hexapod_layout(m);
  plan.servo = find_servo(m, plan.layout);
  if (m->opt.integrator != mjINT_EULER) {
    throw MujocoError(
        "the servo step integrates as MuJoCo's Euler does (engine/servo_step.h): "
        "set <option integrator=\"Euler\">");
  }
  return plan;
}

void read_controller_inputs(const EpisodePlan& plan, const double* qpos, const double* qvel,
                            double* in) {
  const HexapodLayout& h = plan.layout;
  const ServoParameters& s = plan.servo;
  for (int l = 0; l < kLegs; ++l) {
    double hip_half = 0.5 * (h.hip_range_hi[l] - h.hip_range_lo[l]);
    double knee_half = 0.5 * (h.knee_range_hi[l] - h.knee_range_lo[l]);
    // the controller's angles: the joints' positions times their signs
    in[2 * l] = h.joint_sign[0] * qpos[h.hip_qpos[l]] / hip_half;
    in[2 * l + 1] = h.joint_sign[1] * qpos[h.knee_qpos[l]] / knee_half;
    // velocities in units of the servo's upper velocity limit
    in[12 + 2 * l] =
        std::clamp(h.joint_sign[0] * qvel[h.hip_qvel[l]] / s.velocity_hi[3 * l], -1.0, 1.0);
    in[12 + 2 * l + 1] =
        std::clamp(h.joint_sign[1] * qvel[h.knee_qvel[l]] / s.velocity_hi[3 * l + 1], -1.0, 1.0);
  }
}

EvaluationResult run_episode(const mjModel* m, const EpisodePlan& plan, mjData* d,
                             std::span<const double> genome, std::int64_t index,
                             EpisodeStart start_from, std::vector<double>* qpos_trace) {
  MujocoSimulator sim(m, plan, d);
  return run_episode(sim, plan, genome, index, start_from, qpos_trace);
}

namespace {

// where the episode began: the torso's pose and orientation
struct EpisodeStartState {
  Pose pose;
  double quat[4];
};

// what the episode counts at every physics step, for the summaries
struct StepTally {
  std::array<long, kLegs> foot_steps{};
  std::array<long, 6> orientation_steps{};  // roll, pitch, yaw above / below the threshold
  long contact_sum = 0;
  long airborne_steps = 0;
};

// the servos' extremes so far
inline void track_servo_extremes(const EpisodeSimulator& sim, const ServoParameters& servo,
                                 EvaluationResult& r) {
  for (int k = 0; k < kServos; ++k) {
    r.max_joint_speed = std::max(r.max_joint_speed, std::abs(sim.qvel()[servo.qvel[k]]));
    r.max_joint_torque =
        std::max(r.max_joint_torque, std::abs(sim.actuator_force(servo.actuator[k])));
  }
}

// feet on the floor, and the orientation relative to the start
inline void tally_step(const EpisodeSimulator& sim, const double* root_quat,
                       const EpisodeStartState& start, StepTally& tally) {
  std::array<bool, kLegs> touching;
  tally.contact_sum += sim.contacts(touching);
  bool any = false;
  for (int l = 0; l < kLegs; ++l) {
    tally.foot_steps[l] += touching[l];
    any = any || touching[l];
  }
  tally.airborne_steps += !any;

  auto rel = quat_relative(start.quat, root_quat);
  auto rpy = quat_to_roll_pitch_yaw(rel.data());
  for (int a = 0; a < 3; ++a) {
    tally.orientation_steps[2 * a] += rpy[a] > kOrientationThreshold;
    tally.orientation_steps[2 * a + 1] += rpy[a] < -kOrientationThreshold;
  }
}

// the streams' sample t (at 10 Hz), after the plausibility check on the torso; false (and r's
// status set) when the torso left the plausible region
inline bool record_sample(const EpisodeSimulator& sim, const HexapodLayout& h, const double* qpos,
                          const Pose& start, int t, EvaluationResult& r) {
  Pose p = torso_pose(h, qpos);
  if (!std::isfinite(p.x + p.y + p.z) || p.z > kMaxTorsoHeight ||
      std::hypot(p.x - start.x, p.y - start.y) > kMaxHorizontalTravel) {
    r.status = Status::kFlyingOff;
    r.reason = "torso left the plausible region at t = " + std::to_string(sim.time()) + " s";
    return false;
  }
  for (int l = 0; l < kLegs; ++l) {
    r.streams[(2 * l) * kSamples + t] = h.joint_sign[0] * qpos[h.hip_qpos[l]];
    r.streams[(2 * l + 1) * kSamples + t] = h.joint_sign[1] * qpos[h.knee_qpos[l]];
  }
  const double values[6] = {p.x, p.y, p.z, p.roll, p.pitch, p.yaw};
  for (int k = 0; k < 6; ++k) r.streams[(12 + k) * kSamples + t] = values[k];
  return true;
}

// the per-step tallies as fractions of the steps run, and the final pose in the world and in
// the start's frame
inline void summarize(const HexapodLayout& h, const double* qpos, const EpisodeStartState& start,
                      const StepTally& tally, EvaluationResult& r) {
  const double n = std::max<double>(1, r.steps);
  for (int l = 0; l < kLegs; ++l) r.duty_factor[l] = tally.foot_steps[l] / n;
  for (int k = 0; k < 6; ++k) r.body_orientation[k] = tally.orientation_steps[k] / n;
  r.mean_contacts = tally.contact_sum / n;
  r.airborne = tally.airborne_steps / n;
  r.final_pose = torso_pose(h, qpos);
  const double dx = r.final_pose.x - start.pose.x, dy = r.final_pose.y - start.pose.y;
  const double c = std::cos(start.pose.yaw), s = std::sin(start.pose.yaw);
  // the rotation since the start in X-Y-Z Euler angles (its third the lab's arrival angle), and
  // the up axis's z in the start's frame
  auto rel = quat_relative(start.quat, qpos + h.root_qpos + 3);
  auto xyz = quat_to_euler_xyz(rel.data());
  r.final_pose_initial = {c * dx + s * dy, -s * dx + c * dy, r.final_pose.z - start.pose.z, xyz[0],
                          xyz[1],          xyz[2],           torso_angles(rel.data()).up_z};
}

}  // namespace

EvaluationResult run_episode(EpisodeSimulator& sim, const EpisodePlan& plan,
                             std::span<const double> genome, std::int64_t index,
                             EpisodeStart start_from, std::vector<double>* qpos_trace) {
  EvaluationResult r;
  r.index = index;
  if (!genome_is_valid(genome, &r.reason)) {
    r.status = Status::kBadGenome;
    return r;
  }
  const HexapodLayout& h = plan.layout;
  FlushSubnormals float_mode;
  try {
    if (start_from == EpisodeStart::kReset) sim.reset();
    sim.prepare();
    const double* qpos = sim.qpos();
    EpisodeStartState start;
    start.pose = torso_pose(h, qpos);
    mju_copy4(start.quat, qpos + h.root_qpos + 3);
    auto trace = [&] {
      if (qpos_trace) qpos_trace->insert(qpos_trace->end(), qpos, qpos + sim.nq());
    };
    trace();

    StepTally tally;
    std::array<double, kServos> targets{};
    const ServoParameters& servo = plan.servo;
    int step = 0;
    for (; step < plan.total_steps; ++step) {
      // targets at 50 Hz, the servo's velocity commands at every physics step
      if (step % plan.control_every == 0) update_targets(plan, genome, sim, targets);
      servo_commands(servo, targets.data(), qpos, plan.timestep, sim.ctrl());
      sim.step();
      trace();

      if (Status s = sim.trouble(&r.reason); s != Status::kValid) {
        r.status = s;
        break;
      }
      track_servo_extremes(sim, servo, r);
      tally_step(sim, qpos + h.root_qpos + 3, start, tally);
      // the streams at 10 Hz
      if ((step + 1) % plan.record_every == 0 &&
          !record_sample(sim, h, qpos, start.pose, (step + 1) / plan.record_every - 1, r)) {
        break;
      }
    }
    r.steps = step + (r.status == Status::kValid ? 0 : 1);
    summarize(h, qpos, start, tally, r);
  } catch (const std::exception& e) {
    r.status = Status::kSimulatorError;
    r.reason = e.what();
  }
  return r;
}

}  // namespace ruda
