// Cases with a known answer, run on MuJoCo and on DART (ruda compare):
//
//   free fall       a free body dropped for 0.5 s without contact: z against z0 - g t^2 / 2
//   standing        the hexapod under neutral control for 3 s: the torso's settling height
//   swinging leg    a femur-tibia leg hinged to the world, no contact, no damping, released at
//                   1 rad: relative drift of total energy over 5 s
//   servo in the air  the hexapod far above the floor, every joint swung +-6 dt rad by the
//                   servo: the largest joint-angle gap between the engines (the servo alone)
//   tripod gait     the hexapod walking an open-loop tripod gait for 3 s: each engine's torso x,
//                   within 10 % of each other (a gait, where random controllers slide)
#pragma once

#include <mujoco/mujoco.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/dart/dart_backend.h"

namespace ruda {

struct ReferenceCase {
  std::string name, quantity, unit;
  double expected = 0;  // the known answer (NaN where there is none: the engines are compared)
  double mujoco = 0, dart = 0;
  double tolerance = 0;  // what passes: |engine - expected| (or |dart - mujoco|) within it
  bool passes = false;
  std::string note;
};

// every case at dart.timestep (which must be set), on DART with dart's collision detector and
// floor; hexapod is the project's model (for the hexapod's cases). throws when the DART backend
// is missing
std::vector<ReferenceCase> run_reference_cases(const mjModel* hexapod, const DartOptions& dart);

nlohmann::json to_json(const ReferenceCase& c);

}  // namespace ruda
