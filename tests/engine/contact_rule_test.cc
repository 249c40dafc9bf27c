#include "engine/contact_rule.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>

namespace ruda {
namespace {

constexpr double kIdentity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

TEST(ContactRuleTest, ASpheresLowestPointIsItsCentreLessItsRadius) {
  const double size[3] = {0.025, 0, 0}, pos[3] = {1, 2, 0.03};
  EXPECT_NEAR(lowest_point_height(mjGEOM_SPHERE, size, pos, kIdentity, 0), 0.005, 1e-15);
  EXPECT_NEAR(lowest_point_height(mjGEOM_SPHERE, size, pos, kIdentity, 0.01), -0.005, 1e-15);
}

TEST(ContactRuleTest, ABoxReachesDownToItsLowestCorner) {
  // the tibia's box (half sizes 0.013 0.013 0.079) upright, then tipped 90 degrees about y
  const double size[3] = {0.013, 0.013, 0.079}, pos[3] = {0, 0, 0.1};
  EXPECT_NEAR(lowest_point_height(mjGEOM_BOX, size, pos, kIdentity, 0), 0.1 - 0.079, 1e-15);
  const double tipped[9] = {0, 0, 1, 0, 1, 0, -1, 0, 0};
  EXPECT_NEAR(lowest_point_height(mjGEOM_BOX, size, pos, tipped, 0), 0.1 - 0.013, 1e-15);
  // 45 degrees about x: the corner reaches (0.013 + 0.079) / sqrt(2) below the centre
  const double c = std::sqrt(0.5);
  const double tilted[9] = {1, 0, 0, 0, c, -c, 0, c, c};
  EXPECT_NEAR(lowest_point_height(mjGEOM_BOX, size, pos, tilted, 0), 0.1 - 0.092 * c, 1e-15);
}

TEST(ContactRuleTest, CapsulesCylindersAndEllipsoidsReachDownAlongTheirTilt) {
  const double pos[3] = {0, 0, 0.5};
  const double c = std::sqrt(0.5);
  // 45 degrees about x: the geom's own z axis has a world z of c
  const double tilted[9] = {1, 0, 0, 0, c, -c, 0, c, c};
  // capsule: radius 0.1, half length 0.2: the radius plus the half length's drop
  const double capsule[3] = {0.1, 0.2, 0};
  EXPECT_NEAR(lowest_point_height(mjGEOM_CAPSULE, capsule, pos, kIdentity, 0), 0.5 - 0.3, 1e-15);
  EXPECT_NEAR(lowest_point_height(mjGEOM_CAPSULE, capsule, pos, tilted, 0), 0.5 - 0.1 - 0.2 * c,
              1e-15);
  // cylinder: the rim's drop, radius times sin(tilt), plus the half length's
  EXPECT_NEAR(lowest_point_height(mjGEOM_CYLINDER, capsule, pos, kIdentity, 0), 0.5 - 0.2, 1e-15);
  EXPECT_NEAR(lowest_point_height(mjGEOM_CYLINDER, capsule, pos, tilted, 0),
              0.5 - 0.1 * c - 0.2 * c, 1e-15);
  // ellipsoid: the support in -z, sqrt(sum (a_i R_zi)^2)
  const double ellipsoid[3] = {0.3, 0.2, 0.1};
  EXPECT_NEAR(lowest_point_height(mjGEOM_ELLIPSOID, ellipsoid, pos, kIdentity, 0), 0.4, 1e-15);
  EXPECT_NEAR(lowest_point_height(mjGEOM_ELLIPSOID, ellipsoid, pos, tilted, 0),
              0.5 - std::sqrt(0.5 * 0.04 + 0.5 * 0.01), 1e-15);
}

TEST(ContactRuleTest, AGeomTouchesWithinTheToleranceAndNotAbove) {
  const double size[3] = {0.025, 0, 0};
  const double resting[3] = {0, 0, 0.025 - 0.001},
               hovering[3] = {0, 0, 0.025 + 0.5 * kTouchTolerance},
               lifted[3] = {0, 0, 0.025 + 2 * kTouchTolerance};
  EXPECT_TRUE(touches_floor(mjGEOM_SPHERE, size, resting, kIdentity, 0));
  EXPECT_TRUE(touches_floor(mjGEOM_SPHERE, size, hovering, kIdentity, 0));
  EXPECT_FALSE(touches_floor(mjGEOM_SPHERE, size, lifted, kIdentity, 0));
}

}  // namespace
}  // namespace ruda
