// Reading an elite's task data (Individual::features, filled by hexapod_scorer).
#pragma once

#include "qd/types.h"
#include "tasks/hexapod/hexapod_scorer.h"

namespace ruda {

// final torso pose in the world frame
inline double final_x(const Individual& i) { return i.features[kFeatureFinalPose + 0]; }
inline double final_y(const Individual& i) { return i.features[kFeatureFinalPose + 1]; }
inline double final_roll(const Individual& i) { return i.features[kFeatureFinalPose + 3]; }
inline double final_pitch(const Individual& i) { return i.features[kFeatureFinalPose + 4]; }
inline double final_yaw(const Individual& i) { return i.features[kFeatureFinalPose + 5]; }
// z of the torso's up axis at the end: +1 upright, -1 on its back
inline double final_up_z(const Individual& i) { return i.features[kFeatureUpZ]; }

// displacement over the episode in the torso's frame at its start: (x, y, yaw)
struct Displacement {
  double x = 0, y = 0, yaw = 0;
};
inline Displacement displacement(const Individual& i) {
  return {i.features[kFeatureFinalPoseInitial + 0], i.features[kFeatureFinalPoseInitial + 1],
          i.features[kFeatureFinalPoseInitial + 5]};
}

}  // namespace ruda
