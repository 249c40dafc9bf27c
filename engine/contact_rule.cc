#include "engine/contact_rule.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

namespace ruda {

double lowest_point_height(int type, const double size[3], const double pos[3], const double mat[9],
                           double floor_z) {
  // mat's last row holds the z components of the geom's own axes
  const double zx = std::abs(mat[6]), zy = std::abs(mat[7]), zz = std::abs(mat[8]);
  double reach = 0;  // how far the geom extends below its centre
  switch (type) {
    case mjGEOM_SPHERE:
      reach = size[0];
      break;
    case mjGEOM_CAPSULE:  // radius, half length along the geom's z axis
      reach = size[0] + zz * size[1];
      break;
    case mjGEOM_CYLINDER:  // the disc's rim: radius times the axis's horizontal tilt
      reach = size[0] * std::sqrt(std::max(0.0, 1 - zz * zz)) + zz * size[1];
      break;
    case mjGEOM_ELLIPSOID:
      reach = std::sqrt(zx * zx * size[0] * size[0] + zy * zy * size[1] * size[1] +
                        zz * zz * size[2] * size[2]);
      break;
    default:  // a box: its lowest corner
      reach = zx * size[0] + zy * size[1] + zz * size[2];
      break;
  }
  return pos[2] - reach - floor_z;
}

}  // namespace ruda
