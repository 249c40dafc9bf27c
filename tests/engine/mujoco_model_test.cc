#include "engine/mujoco_model.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <fstream>
#include <limits>

#include "engine/episode.h"
#include "engine/hexapod.h"
#include "tests/engine/test_models.h"
#include "tests/engine/util/test_files.h"

namespace ruda {
namespace {

std::string read_hexapod_xml() {
  std::ifstream in(default_model_path());
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST(MujocoModelTest, MissingFileIsAnErrorNotAnExit) {
  EXPECT_EQ(testing::error_message<MujocoError>([] { load_model("/no/such/hexapod.xml"); }),
            "model file not found: /no/such/hexapod.xml");
}

TEST(MujocoModelTest, MalformedXmlIsAnErrorNamingTheProblem) {
  std::string msg = testing::error_message<MujocoError>(
      [] { load_model_from_string("<mujoco><worldbody><body>"); });
  EXPECT_NE(msg.find("cannot load model"), std::string::npos) << msg;
  msg = testing::error_message<MujocoError>([] {
    load_model_from_string(
        "<mujoco><worldbody><geom type=\"sphere\" size=\"-1\"/></worldbody></mujoco>");
  });
  EXPECT_NE(msg.find("cannot load model"), std::string::npos) << msg;
}

TEST(MujocoModelTest, MujocoErrorsThrowInsteadOfExiting) {
  install_mujoco_handlers();
  EXPECT_THROW(mju_error("deliberate"), MujocoError);
}

TEST(MujocoModelTest, HexapodLayoutFindsEveryPart) {
  HexapodLayout h = find_hexapod_layout(testing::hexapod_model());
  EXPECT_EQ(h.root_qpos, 0);
  for (int l = 0; l < kLegs; ++l) {
    EXPECT_GE(h.foot_geom[l], 0);
    EXPECT_DOUBLE_EQ(h.hip_range_hi[l], 1.570796);
    // the tibia's box and its foot sphere: the geoms the contact rule looks at
    ASSERT_EQ(h.tibia_geoms[l].size(), 2u);
    EXPECT_EQ(h.tibia_geoms[l][1], h.foot_geom[l]);
  }
  // the lab's joint convention: hip -alpha, knee +beta, ankle +beta
  EXPECT_EQ(h.joint_sign, (std::array<double, 3>{-1, 1, 1}));
}

TEST(MujocoModelTest, JointSignsComeFromTheModelAndMustBeOneOrMinusOne) {
  const std::string xml = read_hexapod_xml();
  const std::string lab = "name=\"leg_joint_signs\" data=\"-1 1 1\"";
  ASSERT_NE(xml.find(lab), std::string::npos);
  auto with = [&](const std::string& data) {
    std::string x = xml;
    x.replace(x.find(lab), lab.size(), "name=\"leg_joint_signs\" data=\"" + data + "\"");
    return load_model_from_string(x);
  };
  // the earlier mapping (ankle = -knee in joint space), reachable to measure the change
  ModelPtr mirrored = with("1 1 -1");
  EXPECT_EQ(find_hexapod_layout(mirrored.get()).joint_sign, (std::array<double, 3>{1, 1, -1}));
  ModelPtr bad = with("1 2 1");
  EXPECT_EQ(testing::error_message<MujocoError>([&] { find_hexapod_layout(bad.get()); }),
            "numeric 'leg_joint_signs' value 2.000000 is not 1 or -1");
  ModelPtr short_one = with("1 1");
  EXPECT_NE(testing::error_message<MujocoError>([&] {
              find_hexapod_layout(short_one.get());
            }).find("three values"),
            std::string::npos);
}

TEST(MujocoModelTest, HexapodHasTheRobotsMassesAndJoints) {
  const mjModel* m = testing::hexapod_model();
  EXPECT_EQ(m->njnt, 19);
  EXPECT_EQ(m->nu, 18);
  EXPECT_EQ(m->nv, 24);
  double total = 0;
  for (int b = 1; b < m->nbody; ++b) total += m->body_mass[b];
  EXPECT_NEAR(total, 2.468, 0.002);
  // the URDF's inertias (hexapod_v2.urdf): the tibia's with its product ixz
  const int tibia = mj_name2id(m, mjOBJ_BODY, "tibia_0");
  EXPECT_NEAR(
      m->body_inertia[3 * tibia] + m->body_inertia[3 * tibia + 1] + m->body_inertia[3 * tibia + 2],
      1.668e-04 + 1.605e-04 + 2.741e-05, 1e-12);
  for (int u = 0; u < m->nu; ++u) {
    EXPECT_TRUE(m->actuator_forcelimited[u]);
    EXPECT_DOUBLE_EQ(m->actuator_forcerange[2 * u + 1], 4.0);
  }
  EXPECT_GE(m->vis.global.offwidth, 640);
  EXPECT_GE(m->vis.global.offheight, 480);
}

TEST(MujocoModelTest, ModelWithoutALegIsAnErrorNamingIt) {
  std::string xml = read_hexapod_xml();
  // the geom and its contact pair renamed
  for (const std::string foot : {"name=\"foot_3\"", "geom2=\"foot_3\""}) {
    ASSERT_NE(xml.find(foot), std::string::npos);
    xml.replace(xml.find(foot), foot.size(), foot.substr(0, foot.find('"') + 1) + "toe_3\"");
    ASSERT_EQ(xml.find(foot), std::string::npos);  // the model names it once
  }
  ModelPtr m = load_model_from_string(xml);
  EXPECT_EQ(testing::error_message<MujocoError>([&] { find_hexapod_layout(m.get()); }),
            "model has no geom named 'foot_3'");
}

TEST(MujocoModelTest, TimestepThatDoesNotDivideTheControlPeriodIsAnError) {
  ModelPtr m(mj_copyModel(nullptr, testing::hexapod_model()));
  m->opt.timestep = 0.003;
  EXPECT_NE(testing::error_message<MujocoError>([&] {
              make_episode_plan(m.get());
            }).find("does not divide"),
            std::string::npos);
}

// the fuzzer's find: timestep="0" made the step count inf and its conversion to int undefined
TEST(MujocoModelTest, ZeroTinyOrNonFiniteTimestepIsAnErrorNotAnOverflow) {
  ModelPtr m(mj_copyModel(nullptr, testing::hexapod_model()));
  for (double dt : {0.0, -0.002, std::nan(""), std::numeric_limits<double>::infinity()}) {
    m->opt.timestep = dt;
    EXPECT_NE(testing::error_message<MujocoError>([&] {
                make_episode_plan(m.get());
              }).find("is not a positive number"),
              std::string::npos)
        << dt;
  }
  m->opt.timestep = 1e-300;  // 3e300 steps: divides, but no int holds the count
  EXPECT_NE(testing::error_message<MujocoError>([&] {
              make_episode_plan(m.get());
            }).find("does not divide"),
            std::string::npos);
}

}  // namespace
}  // namespace ruda
