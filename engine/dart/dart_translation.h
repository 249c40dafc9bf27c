// Private to the DART module (build/libruda_dart.so): what the translation of an mjModel into
// a DART world leaves for the simulators that step copies of it. Compiled for baseline x86-64
// so that DART's Eigen objects keep the layout libdart was built with (dart_backend.h); nothing
// of DART or Eigen leaves the module.
#pragma once

#if defined(__AVX__)
#error "the DART module must be compiled for baseline x86-64 (see engine/dart_backend.h)"
#endif

#include <mujoco/mujoco.h>

#include <dart/dart.hpp>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/dart/dart_backend.h"
#include "engine/episode_simulator.h"

namespace ruda::dart_module {

// the DART names the module's files use
using dart::dynamics::BodyNode;
using dart::dynamics::DegreeOfFreedom;
using dart::dynamics::FreeJoint;
using dart::dynamics::RevoluteJoint;
using dart::dynamics::ShapeNode;
using dart::dynamics::Skeleton;
using dart::dynamics::SkeletonPtr;
using dart::dynamics::WeldJoint;
using dart::simulation::WorldPtr;

// ODE's global set-up runs in its collision detector's constructor and destructor, and DART's
// cloning has crashed from several threads: worlds are made and dropped under this lock
extern std::mutex g_world_mutex;

// an object's MuJoCo name, or its type and index when it has none
std::string name_of(const mjModel* m, mjtObj type, int id);

// the error for what the translation does not cover (the CLI's kind 1)
std::invalid_argument untranslatable(const std::string& what);

// a MuJoCo position and quaternion as a DART transform
Eigen::Isometry3d pose(const double* pos, const double* quat);

// one actuator's law on one degree of freedom: DART's own servo for a velocity actuator (ctrl is
// the commanded velocity), the affine torque law otherwise
struct Actuator {
  int dof = -1;  // index into the simulator's dofs
  bool servo = false;
  double gain = 0, bias[3] = {0, 0, 0}, gear = 1;
  bool ctrl_limited = false, force_limited = false;
  double ctrl_lo = 0, ctrl_hi = 0, force_lo = 0, force_hi = 0;
};

// where a MuJoCo hinge lives in qpos/qvel
struct HingeSlot {
  int joint = -1, qpos = -1, qvel = -1;
};

// everything simulators share, fixed after the build
struct Translation {
  ~Translation() {
    std::lock_guard lock(g_world_mutex);
    world.reset();
  }
  const mjModel* m = nullptr;
  WorldPtr world;  // the template, never stepped
  std::string collision;
  std::string floor;    // box or plane (DartOptions)
  int root_joint = -1;  // MuJoCo's free joint, or -1 for a fixed base
  int root_body = -1;
  std::vector<HingeSlot> hinges;  // in DART dof order of the robot's hinges
  std::vector<Actuator> actuators;
  std::vector<std::string> body_names;  // DART body node per MuJoCo body ("" for the world)
  std::vector<std::pair<int, int>> tibia_geoms;  // (geom, leg) for the contact rule
  double floor_z = 0;
  std::vector<std::string> shape_names;  // DART shape node name per MuJoCo geom ("" if none)
  std::string floor_shape;
};

// translates m into t, checking first that m is what the translation covers; throws
// std::invalid_argument (untranslatable) naming what it is not
void translate(const mjModel* m, const DartOptions& options, Translation& t);

// a simulator stepping its own copy of the translation's world (keeps the translation alive)
std::unique_ptr<EpisodeSimulator> make_simulator(std::shared_ptr<const Translation> translation);

}  // namespace ruda::dart_module
