#include "engine/contact_pairs.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/mujoco_model.h"
#include "tests/engine/test_models.h"

namespace ruda {
namespace {

// a floor and a body with two colliding geoms (a box and a sphere) and one drawn only;
// `pairs` goes into <contact>, `option` into <option>
std::string two_geom_model(const std::string& pairs, const std::string& option,
                           const std::string& sphere_friction = "1 0.005 0.0001") {
  return R"(<mujoco><option )" + option + R"(/>
  <worldbody>
    <geom name="floor" type="plane" size="5 5 0.1" contype="0" conaffinity="1"/>
    <body name="b" pos="0 0 0.2"><freejoint/>
      <geom name="box" type="box" size="0.1 0.1 0.1" contype="1" conaffinity="0"/>
      <geom name="ball" type="sphere" size="0.05" pos="0.2 0 0" contype="1" conaffinity="0"
            friction=")" +
         sphere_friction + R"("/>
      <geom name="drawn" type="sphere" size="0.05" pos="-0.2 0 0" contype="0" conaffinity="0"/>
    </body>
  </worldbody>
  <contact>)" +
         pairs + "</contact></mujoco>";
}

const std::string kBothPairs =
    R"(<pair geom1="floor" geom2="box"/><pair geom1="ball" geom2="floor"/>)";

std::string refusal(const std::string& xml) {
  ModelPtr m = load_model_from_string(xml);
  try {
    check_pairs_restate_geoms(m.get());
  } catch (const MujocoError& e) {
    return e.what();
  }
  return "";
}

TEST(ContactPairsTest, PairsThatRestateTheGeomsContactsAreTaken) {
  EXPECT_EQ(refusal(two_geom_model(kBothPairs, R"(collision="predefined")")), "");
  // other collision modes: MuJoCo's own rules, nothing to check
  EXPECT_EQ(refusal(two_geom_model(R"(<pair geom1="floor" geom2="box"/>)", "")), "");
}

TEST(ContactPairsTest, AMissingPairIsNamed) {
  const std::string why =
      refusal(two_geom_model(R"(<pair geom1="floor" geom2="box"/>)", R"(collision="predefined")"));
  EXPECT_NE(why.find("pair 'floor' / 'ball' collides by contype and conaffinity but is not listed"),
            std::string::npos)
      << why;
}

TEST(ContactPairsTest, APairTheGeomsDoNotAllowIsNamed) {
  const std::string why = refusal(two_geom_model(
      kBothPairs + R"(<pair geom1="floor" geom2="drawn"/>)", R"(collision="predefined")"));
  EXPECT_NE(why.find("'drawn' is not a contact the geoms' contype and conaffinity allow"),
            std::string::npos)
      << why;
}

TEST(ContactPairsTest, APairWhoseParametersDifferFromTheGeomsMixIsNamed) {
  // the geom's friction raised above the floor's, the pair's left at MuJoCo's default: MuJoCo
  // would not use it
  std::string why =
      refusal(two_geom_model(kBothPairs, R"(collision="predefined")", "1.5 0.005 0.0001"));
  EXPECT_NE(why.find("'ball' has a friction other than its geoms mix to"), std::string::npos)
      << why;
  why = refusal(two_geom_model(
      R"(<pair geom1="floor" geom2="box" condim="1"/><pair geom1="ball" geom2="floor"/>)",
      R"(collision="predefined")"));
  EXPECT_NE(why.find("'box' has a condim other than"), std::string::npos) << why;
}

TEST(ContactPairsTest, TheHexapodsPairsAreItsGeomsContacts) {
  const mjModel* m = testing::hexapod_model();
  EXPECT_EQ(m->opt.collision, mjCOL_PAIR);
  EXPECT_EQ(m->npair, 25);  // the torso and, per leg, coxa, femur and tibia boxes and the foot
  EXPECT_NO_THROW(check_pairs_restate_geoms(m));
}

}  // namespace
}  // namespace ruda
