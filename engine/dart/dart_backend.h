// The DART backend: the same hexapod, controllers and episodes on DART 6.12 (the simulator the
// paper used), to measure how far the two engines disagree and what each costs.
//
// The translation is built from the compiled mjModel (never DART's MJCF parser, which ignores
// actuators, timestep, gravity, friction and rotational inertia): bodies with their masses and
// full inertia tensors, joints with axes, limits, damping, springs and friction loss, the
// collision geoms and the floor, friction, gravity and the timestep. The servo law is the
// model's own actuator law (force = gain ctrl + b0 + b1 q + b2 qdot, clipped to the force range),
// applied as a joint torque every step. What cannot be translated is an error naming it.
//
// What differs, and stays different (see docs/engines.md):
// - armature: DART 6.12 has none; it is folded into the child body's inertia about the joint
//   axis, which adds it to the joint's diagonal of the mass matrix (as MuJoCo does) but also
//   couples it to the parent's rotation about that axis;
// - contacts and limits are hard LCP constraints (MuJoCo's are soft); friction pyramids of two
//   directions; DART combines friction by the minimum (MuJoCo by the maximum), so each robot
//   shape gets the larger of its own and the floor's coefficient.
//
// Debian's DART is built for baseline x86-64: its Eigen objects are laid out for 16-byte
// alignment and plain malloc, while this project builds for the machine's AVX2. The backend is
// therefore a module of its own (build/libruda_dart.so, compiled for baseline x86-64), loaded
// with dlopen when first needed; only plain types cross between it and the rest.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "engine/episode_simulator.h"

namespace ruda {

// the collision detector a DART world uses unless told otherwise: Bullet, as the lab's AURORA
// hexapod (fit_hexapod.hpp); ode, fcl or dart on request (docs: engines)
inline constexpr const char* kDefaultDartCollision = "bullet";
// "ode", "bullet", "fcl" or "dart"; throws std::invalid_argument naming the choices otherwise
inline void check_dart_collision(const std::string& name) {
  if (name != "ode" && name != "bullet" && name != "fcl" && name != "dart")
    throw std::invalid_argument("unknown collision detector '" + name +
                                "' (ode, bullet, fcl or dart)");
}

// the floor a DART world stands the robot on, for the model's floor plane: "box", as the lab's
// robot_dart (add_floor) and hexapod_dart: a box 10 m wide and 0.1 m thick whose top face is the
// plane; or "plane", the plane itself (ruda's DART floor before the box; on it Bullet lets a
// sliding box sink, docs/engines.md)
inline constexpr const char* kDefaultDartFloor = "box";
// "box" or "plane"; throws std::invalid_argument naming the choices otherwise
inline void check_dart_floor(const std::string& name) {
  if (name != "box" && name != "plane")
    throw std::invalid_argument("unknown DART floor '" + name + "' (box or plane)");
}

struct DartOptions {
  double timestep = 0;                            // s; 0: the model's
  std::string collision = kDefaultDartCollision;  // bullet, ode, fcl or dart
  std::string floor = kDefaultDartFloor;          // box or plane
};

// what DART made of a MuJoCo body and joint, for checks against the mjModel
struct DartBodyFacts {
  double mass = 0;
  double com[3] = {0, 0, 0};  // in the body frame
  double inertia[9] = {};     // about the com, body axes, row-major (armature folded in)
};
struct DartJointFacts {
  double lower = 0, upper = 0;  // rad
  bool limited = false;
  double velocity_lower = 0, velocity_upper = 0;  // rad/s: unbounded on a servo (DART 6.9's)
  double damping = 0;
  double axis[3] = {0, 0, 0};  // in the child body's frame
};

// an immutable translation of one mjModel; simulators are independent copies of it
class DartModel {
 public:
  virtual ~DartModel() = default;

  // a world of its own in MuJoCo's layout (episode_simulator.h), at the model's initial state;
  // build every simulator before any parallel section (DART's set-up is not thread-safe), then
  // use each from one thread at a time
  virtual std::unique_ptr<EpisodeSimulator> make_simulator() const = 0;

  virtual double timestep() const = 0;
  virtual std::string collision() const = 0;
  virtual std::string floor() const = 0;
  virtual DartBodyFacts body(int mujoco_body) const = 0;     // bodies 1 .. nbody-1
  virtual DartJointFacts joint(int mujoco_joint) const = 0;  // hinge joints
};

// whether the backend was built and loads; otherwise *why says what is missing
bool dart_backend_available(std::string* why = nullptr);

// translates m (which must outlive the result); throws std::runtime_error when the backend is
// missing and std::invalid_argument naming a model feature or option it cannot translate
std::shared_ptr<const DartModel> make_dart_model(const mjModel* m, const DartOptions& options);

}  // namespace ruda
