#include "engine/episode.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <utility>

#include "engine/controller.h"
#include "engine/orientation.h"
#include "engine/random_genomes.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

using testing::hexapod_model;
using testing::results_identical;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

class EpisodeTest : public ::testing::Test {
 protected:
  const mjModel* m = hexapod_model();
  EpisodePlan plan = make_episode_plan(m);
  DataPtr d = make_data(m);

  EvaluationResult run(const Genome& g) { return run_episode(m, plan, d.get(), g, 0); }
  double stream(const EvaluationResult& r, int s, int t) { return r.streams[s * kSamples + t]; }
};

TEST_F(EpisodeTest, StandsStillUnderNeutralControl) {
  EvaluationResult r = run(Genome(kGenomeSize, 0.0));
  ASSERT_TRUE(r.valid()) << r.reason;
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << "warning " << w;
  // after settling (1 s) the torso neither sinks nor tilts nor drifts
  const double z1 = stream(r, 14, 9), z3 = stream(r, 14, 29);
  EXPECT_GT(z3, 0.10);
  EXPECT_LT(std::abs(z3 - z1), 0.005);
  EXPECT_LT(std::hypot(r.final_pose.x, r.final_pose.y), 0.005);
  // upright and level: the paper's pitch pi/2 (orientation.h)
  EXPECT_LT(std::abs(r.final_pose.roll), 0.01);
  EXPECT_LT(std::abs(r.final_pose.pitch - M_PI / 2), 0.01);
  EXPECT_LT(std::abs(r.final_pose.yaw), 0.01);
  EXPECT_GT(r.final_pose.up_z, 0.9999);
  // airborne only while it drops onto its feet from the start's 0.15 m
  EXPECT_LT(r.airborne, 0.05);
}

// a genome whose network outputs constants: all weights zero, the output biases giving
// tanh = hip on the hips and knee on the knees
Genome constant_targets(double hip, double knee) {
  Genome g(kGenomeSize, 0.0);
  for (int l = 0; l < kLegs; ++l) {
    g[296 + 2 * l] = std::atanh(hip);
    g[296 + 2 * l + 1] = std::atanh(knee);
  }
  return g;
}

TEST_F(EpisodeTest, AConstantKneeTargetStandsTheTorsoWhereTheLabsKinematicsPutIt) {
  // the lab's leg: the ankle's joint target equals the knee's, so the tibia stays vertical
  // and the knee angle beta lowers the foot by 0.081 sin(beta) below the femur's root; the
  // foot's lowest point is 0.11095 + 0.025 below the ankle
  for (auto [knee, beta] : {std::pair{0.5, M_PI / 4}, {-0.5, -M_PI / 4}}) {
    EvaluationResult r = run(constant_targets(0, knee));
    ASSERT_TRUE(r.valid()) << r.reason;
    const double expected = 0.081 * std::sin(beta) + 0.11095 + 0.025;  // 0.193 and 0.079 m
    EXPECT_NEAR(r.final_pose.z, expected, 0.005) << "beta " << beta;
    for (int l = 0; l < kLegs; ++l) {
      EXPECT_NEAR(d->qpos[plan.layout.knee_qpos[l]], beta, 0.02);
      EXPECT_NEAR(d->qpos[plan.layout.ankle_qpos[l]], beta, 0.02);
      EXPECT_GT(r.duty_factor[l], 0.9);
    }
  }
}

TEST_F(EpisodeTest, TheControllerSeesAndCommandsItsOwnAngles) {
  // a hip output of +0.5 is alpha = +pi/4, the joint's target -pi/4 (the lab's sign), and the
  // streams record alpha itself
  EvaluationResult r = run(constant_targets(0.5, 0));
  ASSERT_TRUE(r.valid()) << r.reason;
  for (int l = 0; l < kLegs; ++l) {
    EXPECT_NEAR(d->qpos[plan.layout.hip_qpos[l]], -M_PI / 4, 0.02);
    EXPECT_NEAR(stream(r, 2 * l, kSamples - 1), M_PI / 4, 0.02);
    ControllerInputs in;
    read_controller_inputs(plan, d->qpos, d->qvel, in.data());
    EXPECT_NEAR(in[2 * l], 0.5, 0.02);
  }
}

TEST_F(EpisodeTest, ARobotDroppedOnItsBackEndsThereWithThePapersPitch) {
  ModelPtr back = load_model_from_string(std::regex_replace(
      read_text(default_model_path()), std::regex("<body name=\"torso\" pos=\"0 0 0.15\">"),
      "<body name=\"torso\" pos=\"0 0 0.3\" euler=\"3.14159265 0 0\">"));
  EpisodePlan back_plan = make_episode_plan(back.get());
  DataPtr bd = make_data(back.get());
  EvaluationResult r = run_episode(back.get(), back_plan, bd.get(), Genome(kGenomeSize, 0.0), 0);
  ASSERT_TRUE(r.valid()) << r.reason;
  EXPECT_LT(r.final_pose.up_z, -0.99);
  EXPECT_NEAR(r.final_pose.pitch, -M_PI / 2, 0.05);
  EXPECT_LT(r.final_pose.z, 0.1);
  // it rests on the tops of its tibia boxes, feet in the air: a tibia's box counts as the
  // leg's contact (the lab's rule), not only its foot
  for (int l = 0; l < kLegs; ++l) EXPECT_GT(r.duty_factor[l], 0.5) << "leg " << l;
}

TEST_F(EpisodeTest, DutyFactorIsNearOneWhenStanding) {
  EvaluationResult r = run(Genome(kGenomeSize, 0.0));
  for (double f : r.duty_factor) EXPECT_GT(f, 0.95);
  for (double f : r.body_orientation) EXPECT_LT(f, 0.05);
}

TEST_F(EpisodeTest, SameGenomeTwiceGivesIdenticalBytes) {
  Genome g = random_genome(3, 1);
  EvaluationResult a = run(g);
  run(random_genome(3, 2));  // something else in between on the same mjData
  EvaluationResult b = run(g);
  EXPECT_TRUE(results_identical(a, b));
}

TEST_F(EpisodeTest, ReusedDataMatchesFreshData) {
  // the reused mjData has a full history (warm-start included); a fresh one has none
  for (int i = 0; i < 3; ++i) run(random_genome(5, i));
  Genome g = random_genome(5, 9);
  EvaluationResult reused = run(g);
  DataPtr fresh = make_data(m);
  EXPECT_TRUE(results_identical(reused, run_episode(m, plan, fresh.get(), g, 0)));
}

TEST_F(EpisodeTest, StreamsHavePlausibleValues) {
  EvaluationResult r = run(random_genome(11, 0));
  ASSERT_TRUE(r.valid()) << r.reason;
  EXPECT_EQ(r.steps, plan.total_steps);
  EXPECT_EQ(plan.total_steps * plan.timestep, 3.0);
  for (int s = 0; s < 12; ++s) {
    for (int t = 0; t < kSamples; ++t) EXPECT_LE(std::abs(stream(r, s, t)), 1.5708 + 0.05);
  }
  for (int t = 0; t < kSamples; ++t) {
    EXPECT_LT(std::abs(stream(r, 12, t)), 2.0);
    EXPECT_GT(stream(r, 14, t), 0.0);
    EXPECT_LT(stream(r, 14, t), 0.5);
    for (int s = 15; s < 18; ++s) EXPECT_LE(std::abs(stream(r, s, t)), M_PI);
    EXPECT_GT(stream(r, 16, t), 0);  // upright: the paper's pitch near pi/2
  }
  // the last sample is the final pose
  EXPECT_EQ(stream(r, 12, kSamples - 1), r.final_pose.x);
  EXPECT_EQ(stream(r, 17, kSamples - 1), r.final_pose.yaw);
  // the robot starts at the origin facing +x: both frames agree
  EXPECT_NEAR(r.final_pose_initial.x, r.final_pose.x, 1e-12);
  EXPECT_NEAR(r.final_pose_initial.y, r.final_pose.y, 1e-12);
  for (double f : r.duty_factor) EXPECT_TRUE(f >= 0 && f <= 1);
}

TEST_F(EpisodeTest, ThePoseInTheStartsFrameHasTheLabsXyzEulerAngles) {
  // the lab's arrival angle: the third X-Y-Z Euler angle of R_start^-1 R_end (orientation_error)
  for (int i = 0; i < 4; ++i) {
    std::vector<double> trace;
    EvaluationResult r =
        run_episode(m, plan, d.get(), random_genome(17, i), 0, EpisodeStart::kReset, &trace);
    ASSERT_TRUE(r.valid()) << r.reason;
    const double* start = trace.data() + plan.layout.root_qpos + 3;
    const double* end = trace.data() + trace.size() - m->nq + plan.layout.root_qpos + 3;
    const auto rel = quat_relative(start, end);
    const auto xyz = quat_to_euler_xyz(rel.data());
    EXPECT_EQ(r.final_pose_initial.roll, xyz[0]);
    EXPECT_EQ(r.final_pose_initial.pitch, xyz[1]);
    EXPECT_EQ(r.final_pose_initial.yaw, xyz[2]);
    // and the world pose has the paper's angles
    const TorsoAngles a = torso_angles(end);
    EXPECT_EQ(r.final_pose.pitch, a.pitch);
    EXPECT_EQ(r.final_pose.up_z, a.up_z);
  }
}

TEST_F(EpisodeTest, RandomControllersMoveTheRobot) {
  double moved = 0;
  for (int i = 0; i < 8; ++i) {
    EvaluationResult r = run(random_genome(13, i));
    moved = std::max(moved, std::hypot(r.final_pose.x, r.final_pose.y));
  }
  EXPECT_GT(moved, 0.1);
}

TEST_F(EpisodeTest, NaNGenomeIsInvalidWithAReason) {
  Genome g(kGenomeSize, 0.1);
  g[100] = std::numeric_limits<double>::quiet_NaN();
  EvaluationResult r = run(g);
  EXPECT_EQ(r.status, Status::kBadGenome);
  EXPECT_EQ(r.reason, "genome value 100 is not finite");
}

TEST_F(EpisodeTest, WrongLengthGenomeIsInvalidWithAReason) {
  EvaluationResult r = run(Genome(12, 0.0));
  EXPECT_EQ(r.status, Status::kBadGenome);
  EXPECT_EQ(r.reason, "genome has 12 values, expected 308");
}

TEST_F(EpisodeTest, UnstableSimulationIsMarkedInvalid) {
  ModelPtr coarse(mj_copyModel(nullptr, m));
  coarse->opt.timestep = 0.1 / 3;  // divides 0.1 s but not 0.02 s: rejected
  EXPECT_THROW(make_episode_plan(coarse.get()), MujocoError);
  // the servo is implicit and stable at any timestep: an absurd gravity makes the state blow up
  coarse->opt.timestep = 0.02;
  coarse->opt.gravity[2] = -1e12;
  EpisodePlan coarse_plan = make_episode_plan(coarse.get());
  DataPtr cd = make_data(coarse.get());
  EvaluationResult r = run_episode(coarse.get(), coarse_plan, cd.get(), random_genome(1, 0), 4);
  EXPECT_FALSE(r.valid());
  EXPECT_TRUE(r.status == Status::kNumericalFailure || r.status == Status::kFlyingOff)
      << status_name(r.status);
  EXPECT_FALSE(r.reason.empty());
  EXPECT_EQ(r.index, 4);
}

}  // namespace
}  // namespace ruda
