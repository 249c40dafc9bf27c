// A camera that follows the torso smoothly: its look-at point trails the torso with a first-order
// lag, so steps and wobbles do not shake the picture while the robot stays in view.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>

namespace ruda {

struct FollowCamera {
  double distance = 1.5;       // m from the look-at point
  double azimuth = 135;        // degrees: from behind the robot's left, looking forward-right
  double elevation = -25;      // degrees: looking down
  double time_constant = 0.3;  // s: how far the look-at point lags the torso
  double lookat[3] = {0, 0, 0};
  bool started = false;

  // moves the look-at point toward the torso position p over dt seconds (jumps there at first)
  void follow(const double p[3], double dt) {
    const double a = started ? 1 - std::exp(-dt / time_constant) : 1;
    for (int k = 0; k < 3; ++k) lookat[k] += a * (p[k] - lookat[k]);
    started = true;
  }

  mjvCamera camera() const {
    mjvCamera c;
    mjv_defaultCamera(&c);
    c.type = mjCAMERA_FREE;
    for (int k = 0; k < 3; ++k) c.lookat[k] = lookat[k];
    c.distance = distance;
    c.azimuth = azimuth;
    c.elevation = elevation;
    return c;
  }
};

}  // namespace ruda
