// The DART module's simulator: a copy of the translated world stepped as an EpisodeSimulator.
// Baseline x86-64 only (dart_translation.h).
#include <array>
#include <cmath>
#include <dart/collision/bullet/BulletCollisionDetector.hpp>
#include <dart/collision/ode/OdeCollisionDetector.hpp>
#include <dart/dart.hpp>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/contact_rule.h"
#include "engine/dart/dart_translation.h"
#include "engine/hexapod.h"
#include "engine/mujoco_model.h"
#include "engine/servo.h"

namespace ruda::dart_module {
namespace {

class DartSimulator final : public EpisodeSimulator {
 public:
  // keeps the translation alive: a simulator may outlive the model it came from
  explicit DartSimulator(std::shared_ptr<const Translation> shared)
      : shared_(std::move(shared)), t_(*shared_) {
    const Translation& t = t_;
    {
      std::lock_guard lock(g_world_mutex);
      world_ = t.world->clone();
    }
    robot_ = world_->getSkeleton("robot");
    if (t.root_joint >= 0) root_ = robot_->getBodyNode(t.body_names[t.root_body]);
    for (const auto& h : t.hinges) {
      dofs_.push_back(robot_->getJoint(name_of(t.m, mjOBJ_JOINT, h.joint))->getDof(0));
    }
    for (const auto& [g, leg] : t.tibia_geoms) {
      if (!t.shape_names[g].empty())
        tibia_shapes_.push_back({find_shape(t.shape_names[g]), g, leg});
    }
    qpos_.assign(t.m->nq, 0);
    qvel_.assign(t.m->nv, 0);
    ctrl_.assign(t.m->nu, 0);
    servo_dof_.assign(dofs_.size(), false);
    for (const Actuator& act : t.actuators) servo_dof_[act.dof] = servo_dof_[act.dof] || act.servo;
    reset();
  }
  ~DartSimulator() override {
    std::lock_guard lock(g_world_mutex);
    robot_.reset();
    world_.reset();
  }

  void reset() override {
    const mjModel* m = t_.m;
    {
      // a fresh collision detector every episode, as the lab's fresh world every evaluation:
      // Bullet keeps contact manifolds from step to step (box against the box floor), which
      // would carry one episode's contacts into the next and make results depend on what the
      // simulator ran before
      std::lock_guard lock(g_world_mutex);
      auto* solver = world_->getConstraintSolver();
      solver->setCollisionDetector(solver->getCollisionDetector()->cloneWithoutCollisionObjects());
    }
    robot_->resetVelocities();
    robot_->resetAccelerations();
    robot_->resetCommands();
    for (std::size_t i = 0; i < dofs_.size(); ++i)
      dofs_[i]->setPosition(m->qpos0[t_.hinges[i].qpos]);
    if (root_) {
      const double* q = m->qpos0 + m->jnt_qposadr[t_.root_joint];
      FreeJoint::setTransformOf(root_, pose(q, q + 3));
    }
    std::fill(ctrl_.begin(), ctrl_.end(), 0.0);
    touching_.fill(false);
    world_->setTime(0);
    mirror();
  }
  void prepare() override { mirror(); }

  void step() override {
    // servos get their velocity command, clipped to ctrlrange (the velocity limits: make_servo);
    // the constraint solver bounds its force by the effort limits; the other actuators the
    // model's torque law, as MuJoCo computes it for a joint transmission
    std::vector<double>& force = force_;
    force.assign(dofs_.size(), 0.0);
    for (int a = 0; a < static_cast<int>(t_.actuators.size()); ++a) {
      const Actuator& act = t_.actuators[a];
      double u = ctrl_[a];
      if (act.ctrl_limited) u = std::clamp(u, act.ctrl_lo, act.ctrl_hi);
      if (act.servo) {
        dofs_[act.dof]->setCommand(u);
        continue;
      }
      const double q = dofs_[act.dof]->getPosition(), qd = dofs_[act.dof]->getVelocity();
      double f = act.gain * u + act.bias[0] + act.bias[1] * q + act.bias[2] * qd;
      if (act.force_limited) f = std::clamp(f, act.force_lo, act.force_hi);
      force[act.dof] += act.gear * f;
    }
    for (std::size_t i = 0; i < dofs_.size(); ++i) {
      if (!servo_dof_[i]) dofs_[i]->setForce(force[i]);
    }
    // the contact rule on the state whose contacts this step solves
    touch_tibias();
    // this step's joint impulses alone, so the servo's force can be read back
    robot_->clearConstraintImpulses();
    world_->step();  // clears forces and commands afterwards
    mirror();
  }

  int nq() const override { return t_.m->nq; }
  const double* qpos() const override { return qpos_.data(); }
  const double* qvel() const override { return qvel_.data(); }
  double* ctrl() override { return ctrl_.data(); }
  double time() const override { return world_->getTime(); }

  // a servo's force: the joint's constraint impulse of the last step over the timestep,
  // clipped to the effort range. DART 6.12 gives each joint one constraint row: the servo's,
  // or while the joint is at a position limit the limit's, whose force is unbounded and which
  // replaces the servo for that step (DART 6.9 kept both); clipped, such a step reads as the
  // effort
  double actuator_force(int a) const override {
    const Actuator& act = t_.actuators.at(a);
    if (!act.servo) return force_.empty() ? 0.0 : force_[act.dof];
    const double f = dofs_[act.dof]->getConstraintImpulse() / world_->getTimeStep();
    return std::clamp(f, act.force_lo, act.force_hi);
  }

  int contacts(std::array<bool, kLegs>& touching) const override {
    touching = touching_;
    return static_cast<int>(world_->getLastCollisionResult().getNumContacts());
  }

  Status trouble(std::string* reason) const override {
    for (double v : qpos_) {
      if (!std::isfinite(v)) {
        *reason = "DART's state became NaN or infinite";
        return Status::kNumericalFailure;
      }
    }
    return Status::kValid;
  }

 private:
  ShapeNode* find_shape(const std::string& name) const {
    for (std::size_t b = 0; b < robot_->getNumBodyNodes(); ++b) {
      for (auto* s : robot_->getBodyNode(b)->getShapeNodes()) {
        if (s->getName() == name) return s;
      }
    }
    return nullptr;
  }

  // which tibias touch the floor by the contact rule (contact_rule.h), from the shapes' poses
  void touch_tibias() {
    const mjModel* m = t_.m;
    touching_.fill(false);
    for (const TibiaShape& s : tibia_shapes_) {
      const Eigen::Isometry3d& T = s.node->getWorldTransform();
      double pos[3], mat[9];
      for (int r = 0; r < 3; ++r) {
        pos[r] = T.translation()[r];
        for (int c = 0; c < 3; ++c) mat[3 * r + c] = T.linear()(r, c);
      }
      touching_[s.leg] =
          touching_[s.leg] ||
          touches_floor(m->geom_type[s.geom], m->geom_size + 3 * s.geom, pos, mat, t_.floor_z);
    }
  }

  // DART's state written into MuJoCo's qpos / qvel layout
  void mirror() {
    const mjModel* m = t_.m;
    if (root_) {
      const int qa = m->jnt_qposadr[t_.root_joint], va = m->jnt_dofadr[t_.root_joint];
      const Eigen::Isometry3d& T = root_->getWorldTransform();
      const Eigen::Quaterniond q(T.linear());
      qpos_[qa + 0] = T.translation().x();
      qpos_[qa + 1] = T.translation().y();
      qpos_[qa + 2] = T.translation().z();
      qpos_[qa + 3] = q.w();
      qpos_[qa + 4] = q.x();
      qpos_[qa + 5] = q.y();
      qpos_[qa + 6] = q.z();
      // MuJoCo's free joint: linear velocity in the world frame, angular in the body's
      const Eigen::Vector3d v = root_->getLinearVelocity();
      const Eigen::Vector3d w = root_->getAngularVelocity(dart::dynamics::Frame::World(), root_);
      for (int k = 0; k < 3; ++k) {
        qvel_[va + k] = v[k];
        qvel_[va + 3 + k] = w[k];
      }
    }
    for (std::size_t i = 0; i < dofs_.size(); ++i) {
      qpos_[t_.hinges[i].qpos] = dofs_[i]->getPosition();
      qvel_[t_.hinges[i].qvel] = dofs_[i]->getVelocity();
    }
  }

  std::shared_ptr<const Translation> shared_;
  const Translation& t_;
  WorldPtr world_;
  SkeletonPtr robot_;
  BodyNode* root_ = nullptr;
  std::vector<DegreeOfFreedom*> dofs_;
  struct TibiaShape {
    const ShapeNode* node;
    int geom, leg;
  };
  std::vector<TibiaShape> tibia_shapes_;
  std::array<bool, kLegs> touching_{};
  std::vector<double> qpos_, qvel_, ctrl_, force_;
  std::vector<bool> servo_dof_;  // driven by Joint::SERVO
};

}  // namespace

std::unique_ptr<EpisodeSimulator> make_simulator(std::shared_ptr<const Translation> translation) {
  return std::make_unique<DartSimulator>(std::move(translation));
}

}  // namespace ruda::dart_module
