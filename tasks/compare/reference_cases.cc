#include "tasks/compare/reference_cases.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "engine/batch_evaluator.h"
#include "engine/controller.h"
#include "engine/dart/dart_backend.h"
#include "engine/dart/dart_evaluator.h"
#include "engine/episode.h"
#include "engine/mujoco_model.h"
#include "engine/mujoco_simulator.h"
#include "engine/servo_step.h"

namespace ruda {
namespace {

constexpr double kNone = std::numeric_limits<double>::quiet_NaN();

// strings moved in: gcc 12 warns falsely (-Wrestrict) on assigning literals to them
ReferenceCase named_case(std::string name, std::string quantity, std::string unit) {
  ReferenceCase c;
  c.name = std::move(name);
  c.quantity = std::move(quantity);
  c.unit = std::move(unit);
  return c;
}

// a copy of m stepping at dt
ModelPtr with_timestep(const mjModel* m, double dt) {
  ModelPtr copy(mj_copyModel(nullptr, m));
  copy->opt.timestep = dt;
  return copy;
}

ReferenceCase free_fall(const DartOptions& dart_options) {
  const double dt = dart_options.timestep;
  ModelPtr m = load_model_from_string(R"(
    <mujoco><worldbody><body name="ball" pos="0 0 2"><freejoint/>
      <geom type="sphere" size="0.05" mass="0.3" contype="0" conaffinity="0"/>
    </body></worldbody></mujoco>)");
  m->opt.timestep = dt;
  const int steps = static_cast<int>(std::lround(0.5 / dt));
  const double t = steps * dt, g = -m->opt.gravity[2];
  DataPtr d = make_data(m.get());
  for (int i = 0; i < steps; ++i) mj_step(m.get(), d.get());
  auto sim = make_dart_model(m.get(), dart_options)->make_simulator();
  sim->prepare();
  for (int i = 0; i < steps; ++i) sim->step();

  ReferenceCase c = named_case("free fall", "height after 0.5 s from 2 m", "m");
  c.expected = 2 - g * t * t / 2;
  c.mujoco = d->qpos[2];
  c.dart = sim->qpos()[2];
  // semi-implicit Euler is first order: its error after time t is g dt t / 2
  c.tolerance = g * dt * t / 2 + 1e-9;
  c.passes = std::abs(c.mujoco - c.expected) <= c.tolerance &&
             std::abs(c.dart - c.expected) <= c.tolerance;
  // appended: gcc 12 warns falsely (-Wrestrict) on "literal" + std::string
  c.note = "both engines integrate with semi-implicit Euler: error g dt t / 2 = ";
  c.note += std::to_string(c.tolerance);
  c.note += " m";
  return c;
}

ReferenceCase standing(const mjModel* hexapod, const DartOptions& dart_options) {
  const double dt = dart_options.timestep;
  ModelPtr m = with_timestep(hexapod, dt);
  const std::vector<Genome> neutral = {Genome(kGenomeSize, 0.0)};
  BatchEvaluator mujoco(m.get(), 1);
  DartEvaluator dart(m.get(), make_dart_model(m.get(), dart_options), 1);
  const EvaluationResult a = mujoco.evaluate(neutral)[0], b = dart.evaluate(neutral)[0];
  ReferenceCase c = named_case("standing", "torso height after 3 s of neutral control", "m");
  c.expected = kNone;
  c.mujoco = a.valid() ? a.final_pose.z : kNone;
  c.dart = b.valid() ? b.final_pose.z : kNone;
  c.tolerance = 0.005;
  c.passes = std::abs(c.dart - c.mujoco) <= c.tolerance;
  c.note = std::string("no analytic answer: soft (MuJoCo) and hard (DART) contacts should agree ") +
           "within 5 mm";
  return c;
}

// total energy of d's state under m (MuJoCo's own energy terms)
double energy(const mjModel* m, mjData* d) {
  mj_forward(m, d);
  return d->energy[0] + d->energy[1];
}

ReferenceCase swinging_leg(const DartOptions& dart_options) {
  const double dt = dart_options.timestep;
  // the hexapod's femur and tibia (masses and inertias from models/hexapod.xml), released at 1 rad
  ModelPtr m = load_model_from_string(R"(
    <mujoco><option><flag energy="enable"/></option>
      <worldbody><body name="femur" pos="0 0 1" euler="0 1 0">
        <inertial pos="0.04175 0 0" mass="0.1872" diaginertia="4.07162e-05 0.000121438 0.000136812"/>
        <joint name="hip" type="hinge" axis="0 1 0"/>
        <geom type="capsule" fromto="0.01 0 0 0.071 0 0" size="0.0143" contype="0" conaffinity="0"/>
        <body name="tibia" pos="0.081 0 0">
          <inertial pos="0.039 0 -0.032" mass="0.0911" diaginertia="0.00019465 0.00019465 1.02639e-05"/>
          <joint name="knee" type="hinge" axis="0 1 0"/>
          <geom type="capsule" fromto="0.039 0 0.035 0.039 0 -0.086" size="0.013" contype="0" conaffinity="0"/>
        </body></body></worldbody></mujoco>)");
  m->opt.timestep = dt;
  const int steps = static_cast<int>(std::lround(5.0 / dt));
  DataPtr d = make_data(m.get());
  const double e0 = energy(m.get(), d.get());
  for (int i = 0; i < steps; ++i) mj_step(m.get(), d.get());
  const double e_mujoco = energy(m.get(), d.get());

  // DART's final state measured with MuJoCo's energy terms, so both use one definition
  auto sim = make_dart_model(m.get(), dart_options)->make_simulator();
  sim->prepare();
  for (int i = 0; i < steps; ++i) sim->step();
  DataPtr e = make_data(m.get());
  mju_copy(e->qpos, sim->qpos(), m->nq);
  mju_copy(e->qvel, sim->qvel(), m->nv);
  const double e_dart = energy(m.get(), e.get());

  ReferenceCase c =
      named_case("swinging leg", "relative energy drift after 5 s (no contact, no damping)", "");
  c.expected = 0;
  const double scale = std::abs(e0) > 0 ? std::abs(e0) : 1;
  c.mujoco = (e_mujoco - e0) / scale;
  c.dart = (e_dart - e0) / scale;
  c.tolerance = 0.05;
  c.passes = std::abs(c.mujoco) <= c.tolerance && std::abs(c.dart) <= c.tolerance;
  c.note = "semi-implicit Euler does not conserve energy exactly; within 5 % passes";
  return c;
}

ReferenceCase servo_in_the_air(const mjModel* hexapod, const DartOptions& dart_options) {
  const double dt = dart_options.timestep;
  // the hexapod 2 m above the floor: no contact, so what differs is the servo alone. every joint
  // swings between +-6 dt rad, flipping every 0.1 s, by the servo law at every step: commands
  // stay below the velocity limit (at the limit DART 6.12 swaps the servo for its velocity-limit
  // row: docs/engines.md "Where the engines agree")
  ModelPtr m = with_timestep(hexapod, dt);
  const EpisodePlan plan = make_episode_plan(m.get());
  m->qpos0[plan.layout.root_qpos + 2] = 2.0;
  DataPtr d = make_data(m.get());
  mj_resetData(m.get(), d.get());
  ServoWorkspace workspace;
  auto sim = make_dart_model(m.get(), dart_options)->make_simulator();
  sim->reset();
  sim->prepare();
  const int steps = static_cast<int>(std::lround(0.4 / dt));
  // a flip asks 2 a / (pi dt) = 3.8 rad/s: below the 5 rad/s limit at any timestep
  const double amplitude = 6 * dt;  // rad
  std::array<double, kServos> targets{};
  double worst = 0;
  for (int i = 0; i < steps; ++i) {
    const double side = (i * dt < 0.1 || (i * dt >= 0.2 && i * dt < 0.3)) ? 1.0 : -1.0;
    for (int k = 0; k < kServos; ++k) targets[k] = amplitude * (k % 3 == 1 ? -side : side);
    servo_commands(plan.servo, targets.data(), d->qpos, dt, d->ctrl);
    servo_step(m.get(), d.get(), plan.servo, workspace);
    servo_commands(plan.servo, targets.data(), sim->qpos(), dt, sim->ctrl());
    sim->step();
    for (int k = 0; k < kServos; ++k) {
      const int q = plan.servo.qpos[k];
      worst = std::max(worst, std::abs(d->qpos[q] - sim->qpos()[q]));
    }
  }
  ReferenceCase c = named_case("servo in the air",
                               "largest joint-angle gap over 0.4 s of +-6 dt rad swings", "rad");
  c.expected = 0;
  c.mujoco = worst;
  c.dart = 0;
  c.tolerance = 0.001;
  c.passes = worst <= c.tolerance;
  c.note =
      "the MuJoCo servo (friction row, 99.9 % of the command a step) against DART's "
      "Joint::SERVO, no contact, commands below the velocity limit";
  return c;
}

// the open-loop tripod gait's joint targets at time t: legs 0, 2, 4 and 1, 3, 5 half a period
// apart at the lab's 1 s period (AURORA's hexapod_controller_simple), hips swinging +-pi/8 and
// knees (with the ankles, the lab's leg) at pi/16 in stance, lifted pi/8 in the forward swing
void tripod_targets(const EpisodePlan& plan, double t, double* targets) {
  for (int leg = 0; leg < kLegs; ++leg) {
    const double phase = 2 * M_PI * t + (leg % 2 ? M_PI : 0);
    const double side = leg < 3 ? -1 : 1;  // legs 0-2 on the right: mirrored hips
    const double alpha = side * (M_PI / 8) * std::sin(phase);
    const double beta = M_PI / 16 - (M_PI / 8) * std::max(0.0, std::cos(phase));
    targets[3 * leg] = plan.layout.joint_sign[0] * alpha;
    targets[3 * leg + 1] = plan.layout.joint_sign[1] * beta;
    targets[3 * leg + 2] = plan.layout.joint_sign[2] * beta;
  }
}

// the torso's x after an episode's length of the tripod gait on sim, by the servo law
double walk_tripod(EpisodeSimulator& sim, const EpisodePlan& plan) {
  sim.reset();
  sim.prepare();
  std::array<double, kServos> targets{};
  for (int i = 0; i < plan.total_steps; ++i) {
    tripod_targets(plan, i * plan.timestep, targets.data());
    servo_commands(plan.servo, targets.data(), sim.qpos(), plan.timestep, sim.ctrl());
    sim.step();
  }
  return sim.qpos()[plan.layout.root_qpos];
}

ReferenceCase tripod_gait(const mjModel* hexapod, const DartOptions& dart_options) {
  const double dt = dart_options.timestep;
  // a gait, where random controllers slide and tumble (docs/engines.md "Where the engines
  // agree"): its feet land and push off, and there the two contact models should agree
  ModelPtr m = with_timestep(hexapod, dt);
  const EpisodePlan plan = make_episode_plan(m.get());
  DataPtr d = make_data(m.get());
  MujocoSimulator mujoco(m.get(), plan, d.get());
  auto dart = make_dart_model(m.get(), dart_options)->make_simulator();
  ReferenceCase c = named_case("tripod gait", "torso x after 3 s of a 1 Hz tripod gait", "m");
  c.expected = kNone;
  c.mujoco = walk_tripod(mujoco, plan);
  c.dart = walk_tripod(*dart, plan);
  c.tolerance = 0.1 * std::abs(c.dart);
  // a robot that does not walk would agree trivially: both must cover 0.3 m
  c.passes = c.mujoco >= 0.3 && c.dart >= 0.3 && std::abs(c.mujoco - c.dart) <= c.tolerance;
  c.note = "no analytic answer: open-loop, the lab's gait period; within 10 % of DART's distance";
  return c;
}

}  // namespace

std::vector<ReferenceCase> run_reference_cases(const mjModel* hexapod, const DartOptions& dart) {
  return {free_fall(dart), standing(hexapod, dart), swinging_leg(dart),
          servo_in_the_air(hexapod, dart), tripod_gait(hexapod, dart)};
}

nlohmann::json to_json(const ReferenceCase& c) {
  auto number = [](double x) {
    return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x);
  };
  return {{"name", c.name},
          {"quantity", c.quantity},
          {"unit", c.unit},
          {"expected", number(c.expected)},
          {"mujoco", number(c.mujoco)},
          {"dart", number(c.dart)},
          {"tolerance", c.tolerance},
          {"passes", c.passes},
          {"note", c.note}};
}

}  // namespace ruda
