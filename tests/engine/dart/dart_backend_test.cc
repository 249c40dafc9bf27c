#include "engine/dart/dart_backend.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "engine/batch_evaluator.h"
#include "engine/controller.h"
#include "engine/dart/dart_evaluator.h"
#include "engine/random_genomes.h"
#include "tests/engine/test_models.h"
#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

using testing::hexapod_model;
using testing::results_identical;

std::string error_of(const mjModel* m, const DartOptions& o = {}) {
  return testing::error_message([&] { make_dart_model(m, o); });
}

TEST(DartBackendTest, MassesInertiasAndJointsAreTheModels) {
  const mjModel* m = hexapod_model();
  const auto dart = make_dart_model(m, {});
  for (int b = 1; b < m->nbody; ++b) {
    SCOPED_TRACE(mj_id2name(m, mjOBJ_BODY, b));
    const DartBodyFacts f = dart->body(b);
    EXPECT_DOUBLE_EQ(f.mass, m->body_mass[b]);
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(f.com[k], m->body_ipos[3 * b + k]);
    // R diag(I) R^T, plus the hinge's armature about its axis
    double R[9];
    mju_quat2Mat(R, m->body_iquat + 4 * b);
    const int j = m->body_jntadr[b];
    const bool hinge = m->body_jntnum[b] == 1 && m->jnt_type[j] == mjJNT_HINGE;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        double expected = 0;
        for (int k = 0; k < 3; ++k)
          expected += R[3 * r + k] * m->body_inertia[3 * b + k] * R[3 * c + k];
        if (hinge)
          expected +=
              m->dof_armature[m->jnt_dofadr[j]] * m->jnt_axis[3 * j + r] * m->jnt_axis[3 * j + c];
        EXPECT_NEAR(f.inertia[3 * r + c], expected, 1e-15) << r << "," << c;
      }
    }
  }
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] != mjJNT_HINGE) continue;
    SCOPED_TRACE(mj_id2name(m, mjOBJ_JOINT, j));
    const DartJointFacts f = dart->joint(j);
    EXPECT_EQ(f.limited, static_cast<bool>(m->jnt_limited[j]));
    EXPECT_EQ(f.lower, m->jnt_range[2 * j]);
    EXPECT_EQ(f.upper, m->jnt_range[2 * j + 1]);
    EXPECT_EQ(f.damping, m->dof_damping[m->jnt_dofadr[j]]);
    // no velocity-limit constraint on the servos' joints, as the lab's DART 6.9: the backend
    // clips the command to ctrlrange itself
    EXPECT_EQ(f.velocity_lower, -std::numeric_limits<double>::infinity());
    EXPECT_EQ(f.velocity_upper, std::numeric_limits<double>::infinity());
    for (int k = 0; k < 3; ++k) EXPECT_EQ(f.axis[k], m->jnt_axis[3 * j + k]);
  }
  EXPECT_EQ(dart->timestep(), m->opt.timestep);
  EXPECT_EQ(make_dart_model(m, {0.001, "bullet"})->timestep(), 0.001);
}

// a free body falling with no floor: semi-implicit Euler on both engines, against the analytic
// z0 - g t^2 / 2, whose error after N steps is exactly g dt t / 2 for this integrator
TEST(DartBackendTest, FreeFallMatchesTheAnalyticSolutionOnBothEngines) {
  ModelPtr m = load_model_from_string(R"(
    <mujoco><option timestep="0.005"/>
      <worldbody><body name="ball" pos="0 0 1"><freejoint/>
        <geom type="sphere" size="0.05" mass="0.3" contype="0" conaffinity="0"/>
      </body></worldbody></mujoco>)");
  const int steps = 60;
  const double t = steps * m->opt.timestep, g = 9.81;
  const double analytic = 1 - g * t * t / 2, integrator_error = g * m->opt.timestep * t / 2;

  DataPtr d = make_data(m.get());
  for (int i = 0; i < steps; ++i) mj_step(m.get(), d.get());
  auto sim = make_dart_model(m.get(), {})->make_simulator();
  sim->prepare();
  for (int i = 0; i < steps; ++i) sim->step();

  EXPECT_NEAR(d->qpos[2], analytic, integrator_error + 1e-9);
  EXPECT_NEAR(sim->qpos()[2], analytic, integrator_error + 1e-9);
  EXPECT_NEAR(d->qpos[2], analytic - integrator_error, 1e-9);
  EXPECT_NEAR(sim->qpos()[2], analytic - integrator_error, 1e-9);
  EXPECT_NEAR(sim->time(), t, 1e-12);
}

// neutral control: the robot settles on its feet; soft (MuJoCo) and hard (DART) contacts differ
// by the MuJoCo feet's penetration, a few millimetres
TEST(DartBackendTest, StandingHeightAgreesBetweenEnginesWithin5mm) {
  const mjModel* m = hexapod_model();
  const std::vector<Genome> neutral = {Genome(kGenomeSize, 0.0)};
  BatchEvaluator mujoco(m, 1);
  DartEvaluator dart(m, make_dart_model(m, {}), 1);
  const auto a = mujoco.evaluate(neutral)[0];
  const auto b = dart.evaluate(neutral)[0];
  ASSERT_TRUE(a.valid() && b.valid()) << a.reason << b.reason;
  EXPECT_GT(a.final_pose.z, 0.10);
  EXPECT_NEAR(a.final_pose.z, b.final_pose.z, 0.005);
  EXPECT_NEAR(b.final_pose.x, 0, 0.005);
  EXPECT_NEAR(b.final_pose.y, 0, 0.005);
  for (int l = 0; l < kLegs; ++l) EXPECT_GT(b.duty_factor[l], 0.9) << "leg " << l;
}

// the lab's leg on both engines: a constant knee target of +pi/4 (ankle joint target the same)
// keeps the tibias vertical and stands the torso at 0.081 sin(pi/4) + 0.136 = 0.193 m, every
// tibia touching by the same contact rule
TEST(DartBackendTest, BothEnginesStandOnTheLabsLegAndCountItsContactsAlike) {
  const mjModel* m = hexapod_model();
  Genome g(kGenomeSize, 0.0);
  for (int l = 0; l < kLegs; ++l) g[296 + 2 * l + 1] = std::atanh(0.5);
  const std::vector<Genome> standing = {g};
  BatchEvaluator mujoco(m, 1);
  DartEvaluator dart(m, make_dart_model(m, {}), 1);
  for (const auto& r : {mujoco.evaluate(standing)[0], dart.evaluate(standing)[0]}) {
    ASSERT_TRUE(r.valid()) << r.reason;
    EXPECT_NEAR(r.final_pose.z, 0.081 * std::sin(M_PI / 4) + 0.11095 + 0.025, 0.005);
    EXPECT_GT(r.final_pose.up_z, 0.999);
    for (int l = 0; l < kLegs; ++l) EXPECT_GT(r.duty_factor[l], 0.9) << "leg " << l;
  }
}

// on its back, with neutral control, the robot rests on the tops of its tibia boxes: the rule
// counts a tibia's box, not only its foot, on both engines
TEST(DartBackendTest, ARobotOnItsBackRestsOnItsTibiaBoxesOnBothEngines) {
  std::string xml = testing::read_all(default_model_path());
  const std::string torso = "<body name=\"torso\" pos=\"0 0 0.15\">";
  xml.replace(xml.find(torso), torso.size(),
              "<body name=\"torso\" pos=\"0 0 0.3\" euler=\"3.14159265 0 0\">");
  ModelPtr back = load_model_from_string(xml);
  const std::vector<Genome> neutral = {Genome(kGenomeSize, 0.0)};
  BatchEvaluator mujoco(back.get(), 1);
  DartEvaluator dart(back.get(), make_dart_model(back.get(), {}), 1);
  for (const auto& r : {mujoco.evaluate(neutral)[0], dart.evaluate(neutral)[0]}) {
    ASSERT_TRUE(r.valid()) << r.reason;
    EXPECT_LT(r.final_pose.up_z, -0.99);
    EXPECT_NEAR(r.final_pose.pitch, -M_PI / 2, 0.05);
    for (int l = 0; l < kLegs; ++l) EXPECT_GT(r.duty_factor[l], 0.5) << "leg " << l;
  }
}

// DART 6.9, the lab's, had no velocity-limit constraint: a load beyond the effort limit
// back-drives a servo past its velocity limit, on DART as on MuJoCo
TEST(DartBackendTest, ALoadBeyondTheEffortBackDrivesTheJointsPastTheirVelocityLimit) {
  std::string xml = testing::read_all(default_model_path());
  const std::string torso = "mass=\"0.6791\"";
  xml.replace(xml.find(torso), torso.size(), "mass=\"40\"");
  ModelPtr heavy = load_model_from_string(xml);
  const std::vector<Genome> neutral = {Genome(kGenomeSize, 0.0)};
  BatchEvaluator mujoco(heavy.get(), 1);
  DartEvaluator dart(heavy.get(), make_dart_model(heavy.get(), {}), 1);
  for (const auto& r : {mujoco.evaluate(neutral)[0], dart.evaluate(neutral)[0]}) {
    ASSERT_TRUE(r.valid()) << r.reason;
    EXPECT_LE(r.max_joint_torque, 4.0);
    EXPECT_GT(r.max_joint_speed, 5.25);
  }
}

TEST(DartBackendTest, TheDefaultCollisionDetectorIsBulletAsTheLabsAurora) {
  EXPECT_EQ(DartOptions{}.collision, "bullet");
  EXPECT_EQ(make_dart_model(hexapod_model(), {})->collision(), "bullet");
}

// the lowest torso height, above its resting 0.05 m, of a 10 cm box sliding for 1 s under gravity
// tilted to (4, 0, -9.81) m/s^2 (friction 0.2: it slides from the start) on DART's floor
double lowest_sliding_box(const std::string& floor) {
  ModelPtr m = load_model_from_string(R"(
    <mujoco><option timestep="0.005" gravity="4 0 -9.81"/><worldbody>
      <geom name="ground" type="plane" size="5 5 0.1" friction="0.2 0.005 0.0001"/>
      <body name="box" pos="0 0 0.05"><freejoint/>
        <geom type="box" size="0.05 0.05 0.05" mass="1" friction="0.2 0.005 0.0001"/></body>
    </worldbody></mujoco>)");
  const auto model = make_dart_model(m.get(), {0, "bullet", floor});
  EXPECT_EQ(model->floor(), floor);
  auto sim = model->make_simulator();
  sim->prepare();
  double lowest = 1;
  for (int i = 0; i < 200; ++i) {
    sim->step();
    lowest = std::min(lowest, sim->qpos()[2] - 0.05);
  }
  EXPECT_GT(sim->qvel()[0], 1.9);  // sliding: (4 - 0.2 g) t = 2.04 m/s after 1 s
  return lowest;
}

// the lab's floor (robot_dart's add_floor): a box 0.1 m thick, its top face on the model's
// plane; Bullet keeps a sliding box on it, where it lets one sink into a plane
TEST(DartBackendTest, TheFloorIsTheLabsBoxOnWhichASlidingBoxStays) {
  EXPECT_EQ(DartOptions{}.floor, "box");
  EXPECT_EQ(make_dart_model(hexapod_model(), {})->floor(), "box");
  EXPECT_GT(lowest_sliding_box("box"), -0.002);
  EXPECT_LT(lowest_sliding_box("plane"), -0.02);
  EXPECT_EQ(error_of(hexapod_model(), {0, "bullet", "carpet"}),
            "unknown DART floor 'carpet' (box or plane)");
}

TEST(DartBackendTest, EpisodesAreDeterministicWhateverTheThreadCount) {
  const mjModel* m = hexapod_model();
  const auto model = make_dart_model(m, {});
  const std::vector<Genome> genomes = random_genomes(4, 6);
  DartEvaluator one(m, model, 1), two(m, model, 2);
  const auto a = one.evaluate(genomes);
  const auto again = one.evaluate(genomes);
  const auto b = two.evaluate(genomes);
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    ASSERT_TRUE(a[i].valid()) << a[i].reason;
    EXPECT_TRUE(results_identical(a[i], again[i])) << i;
    EXPECT_TRUE(results_identical(a[i], b[i])) << i;
  }
}

TEST(DartBackendTest, WhatCannotBeTranslatedIsAnErrorNamingIt) {
  ModelPtr ball = load_model_from_string(R"(
    <mujoco><worldbody><body name="arm"><joint name="shoulder" type="ball"/>
      <geom type="capsule" size="0.02 0.1"/></body></worldbody></mujoco>)");
  EXPECT_EQ(error_of(ball.get()),
            "the DART backend cannot translate joint 'shoulder' (ball joint)");
  ModelPtr mesh_like = load_model_from_string(R"(
    <mujoco><worldbody><geom name="ground" type="plane" size="1 1 0.1"/>
      <body name="a"><freejoint/><geom name="a" type="box" size="0.1 0.1 0.1" contype="1" conaffinity="1"/></body>
      <body name="b" pos="1 0 0"><freejoint/><geom type="sphere" size="0.1"/></body>
    </worldbody></mujoco>)");
  EXPECT_NE(error_of(mesh_like.get()).find("more than one body attached to the world"),
            std::string::npos);
  // contact pairs: only those that restate the geoms' contacts (the hexapod's translate)
  ModelPtr extra_pair = load_model_from_string(R"(
    <mujoco><worldbody><geom name="ground" type="plane" size="1 1 0.1"/>
      <body name="a"><freejoint/><geom name="a" type="box" size="0.1 0.1 0.1"/></body>
    </worldbody><contact><pair geom1="ground" geom2="a"/></contact></mujoco>)");
  EXPECT_NE(error_of(extra_pair.get()).find("explicit contact pairs beside the dynamic ones"),
            std::string::npos);
  // FCL and DART's own detector cannot take a plane; the lab's box floor they can
  EXPECT_NE(
      error_of(hexapod_model(), {0, "fcl", "plane"}).find("or floor plane (use ode or bullet)"),
      std::string::npos);
  EXPECT_EQ(error_of(hexapod_model(), {0, "fcl"}), "");
  EXPECT_EQ(error_of(hexapod_model(), {0, "dart"}), "");
  EXPECT_NE(error_of(hexapod_model(), {0, "havok"}).find("unknown collision detector 'havok'"),
            std::string::npos);
}

}  // namespace
}  // namespace ruda
