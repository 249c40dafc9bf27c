// What an episode needs from a physics engine, so that MuJoCo and DART run one episode logic.
//
// The state is seen in MuJoCo's layout whatever the engine: qpos and qvel indexed like the
// mjModel's arrays (the free root first: x y z qw qx qy qz), ctrl like its actuators. The
// controller, the recording and every summary are then the same code on both engines.
#pragma once

#include <array>
#include <string>

#include "engine/evaluation.h"

namespace ruda {

class EpisodeSimulator {
 public:
  virtual ~EpisodeSimulator() = default;

  // back to the model's initial state (time 0)
  virtual void reset() = 0;
  // derived quantities of the current state, before the first step of an episode
  virtual void prepare() = 0;
  // one timestep with the current ctrl (the servos' velocity commands, see servo.h)
  virtual void step() = 0;

  // the arrays stay at the same address for the simulator's life
  virtual int nq() const = 0;
  virtual const double* qpos() const = 0;  // (nq)
  virtual const double* qvel() const = 0;  // (nv)
  virtual double* ctrl() = 0;              // (nu)
  virtual double time() const = 0;         // s

  // after a step: which legs touch the floor by the contact rule (contact_rule.h), at the state
  // whose contacts the step solved; returns the engine's number of contacts
  virtual int contacts(std::array<bool, kLegs>& foot_on_floor) const = 0;
  // after a step: the force actuator a exerted during it (N·m; a servo: within its effort)
  virtual double actuator_force(int a) const = 0;
  // after a step: numerical trouble the engine reported, as a status (kValid: none)
  virtual Status trouble(std::string* reason) const = 0;
};

}  // namespace ruda
