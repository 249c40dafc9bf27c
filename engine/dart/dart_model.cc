// The DART module (build/libruda_dart.so): mjModel -> DART world, and DART seen as an
// EpisodeSimulator. Compiled for baseline x86-64 so that DART's Eigen objects keep the layout
// libdart was built with (dart_backend.h); nothing of DART or Eigen leaves this file.
#if defined(__AVX__)
#error "the DART module must be compiled for baseline x86-64 (see engine/dart_backend.h)"
#endif

#include <cmath>
#include <dart/collision/bullet/BulletCollisionDetector.hpp>
#include <dart/collision/ode/OdeCollisionDetector.hpp>
#include <dart/dart.hpp>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/contact_pairs.h"
#include "engine/contact_rule.h"
#include "engine/dart/dart_backend.h"
#include "engine/hexapod.h"
#include "engine/mujoco_model.h"
#include "engine/servo.h"

namespace ruda {
namespace {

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
std::mutex g_world_mutex;

std::string name_of(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n && *n ? n : std::string(mju_type2Str(type)) + " " + std::to_string(id);
}

std::invalid_argument untranslatable(const std::string& what) {
  return std::invalid_argument("the DART backend cannot translate " + what);
}

Eigen::Isometry3d pose(const double* pos, const double* quat) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  t.linear() =
      Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  return t;
}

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

// the collision detector by name; each is checked against the shapes the model uses
std::shared_ptr<dart::collision::CollisionDetector> make_detector(const std::string& name,
                                                                  bool capsules, bool plane) {
  if (name == "ode") return dart::collision::OdeCollisionDetector::create();
  if (name == "bullet") return dart::collision::BulletCollisionDetector::create();
  if (name == "fcl" || name == "dart") {
    // measured (README): FCL turns capsules into spheres and planes into thin boxes on the
    // wrong axis; DART's own detector handles boxes and spheres only
    if (capsules || plane) {
      throw std::invalid_argument("collision detector '" + name +
                                  "' does not support this model's capsules or floor plane "
                                  "(use ode or bullet)");
    }
    if (name == "fcl") return dart::collision::FCLCollisionDetector::create();
    return dart::collision::DARTCollisionDetector::create();
  }
  throw std::invalid_argument("unknown collision detector '" + name +
                              "' (ode, bullet, fcl or dart)");
}

// --- the translation, one concern at a time (Model::build puts them in order) ---

// what the translation does not cover in the model as a whole, its bodies and joints; returns
// the one body attached to the world
int check_bodies_and_joints(const mjModel* m) {
  if (m->ntendon) throw untranslatable("tendons (" + std::to_string(m->ntendon) + ")");
  if (m->neq) throw untranslatable("equality constraints (" + std::to_string(m->neq) + ")");
  if (m->nmocap) throw untranslatable("mocap bodies");
  if (m->nexclude) throw untranslatable("contact exclusions");
  // pairs only where they restate the geoms' contype/conaffinity, which the translation reads
  if (m->npair && m->opt.collision != mjCOL_PAIR)
    throw untranslatable("explicit contact pairs beside the dynamic ones");
  check_pairs_restate_geoms(m);
  int roots = 0, root_body = -1;
  for (int b = 1; b < m->nbody; ++b) {
    const std::string body = "body '" + name_of(m, mjOBJ_BODY, b) + "'";
    if (m->body_jntnum[b] > 1) throw untranslatable(body + " with more than one joint");
    if (m->body_parentid[b] == 0) {
      if (++roots > 1) throw untranslatable("more than one body attached to the world");
      root_body = b;
    }
    if (m->body_jntnum[b] == 1) {
      const int j = m->body_jntadr[b];
      const int type = m->jnt_type[j];
      const std::string joint = "joint '" + name_of(m, mjOBJ_JOINT, j) + "'";
      if (type == mjJNT_SLIDE || type == mjJNT_BALL)
        throw untranslatable(joint + " (" + (type == mjJNT_SLIDE ? "slide" : "ball") + " joint)");
      if (type == mjJNT_FREE && m->body_parentid[b] != 0)
        throw untranslatable(joint + ": a free joint below another body");
    }
  }
  if (root_body < 0) throw untranslatable("a model without bodies");
  return root_body;
}

// the actuators the translation covers: fixed or affine laws on hinges, no activation dynamics
void check_actuators(const mjModel* m) {
  for (int a = 0; a < m->nu; ++a) {
    const std::string actuator = "actuator '" + name_of(m, mjOBJ_ACTUATOR, a) + "'";
    if (m->actuator_trntype[a] != mjTRN_JOINT) throw untranslatable(actuator + ": not on a joint");
    if (m->jnt_type[m->actuator_trnid[2 * a]] != mjJNT_HINGE)
      throw untranslatable(actuator + ": not on a hinge");
    if (m->actuator_dyntype[a] != mjDYN_NONE)
      throw untranslatable(actuator + ": activation dynamics");
    if (m->actuator_gaintype[a] != mjGAIN_FIXED || m->actuator_biastype[a] == mjBIAS_USER)
      throw untranslatable(actuator + ": a gain or bias that is not fixed or affine");
  }
}

bool collides(const mjModel* m, int g) { return m->geom_contype[g] || m->geom_conaffinity[g]; }

bool pair_collides(const mjModel* m, int a, int b) {
  return (m->geom_contype[a] & m->geom_conaffinity[b]) ||
         (m->geom_contype[b] & m->geom_conaffinity[a]);
}

// what the colliding geoms ask of the world: the floor, the shapes the detector must handle
struct GeomSurvey {
  bool capsules = false, plane = false;
  double max_friction = 0;
  int floor = -1;
};

// geoms: which collide, what the floor is; robot-robot pairs are not translated
GeomSurvey survey_geoms(const mjModel* m) {
  GeomSurvey s;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!collides(m, g)) continue;
    const std::string geom = "geom '" + name_of(m, mjOBJ_GEOM, g) + "'";
    s.max_friction = std::max(s.max_friction, m->geom_friction[3 * g]);
    if (m->geom_condim[g] > 3)
      throw untranslatable(geom + ": condim > 3 (torsional or rolling friction)");
    const int type = m->geom_type[g];
    if (m->geom_bodyid[g] == 0) {
      if (type != mjGEOM_PLANE) throw untranslatable(geom + " on the world: only a plane floor");
      if (s.floor >= 0) throw untranslatable("more than one floor plane");
      s.floor = g;
      s.plane = true;
      continue;
    }
    if (type != mjGEOM_BOX && type != mjGEOM_SPHERE && type != mjGEOM_CAPSULE &&
        type != mjGEOM_CYLINDER && type != mjGEOM_ELLIPSOID)
      throw untranslatable(geom + " of type " + std::to_string(type) +
                           " (mesh, height field or plane on a body)");
    s.capsules |= type == mjGEOM_CAPSULE;
    for (int h = g + 1; h < m->ngeom; ++h) {
      const int bg = m->geom_bodyid[g], bh = m->geom_bodyid[h];
      if (bh == 0 || bg == bh || m->body_parentid[bh] == bg || m->body_parentid[bg] == bh) continue;
      if (pair_collides(m, g, h)) {
        throw untranslatable(geom + " and geom '" + name_of(m, mjOBJ_GEOM, h) +
                             "' colliding with each other (only contacts with the floor are)");
      }
    }
  }
  return s;
}

// the world: gravity, timestep, collision detector
void create_world(const mjModel* m, const DartOptions& o, const GeomSurvey& geoms, Translation& t) {
  t.world = dart::simulation::World::create("ruda");
  t.world->setGravity(Eigen::Vector3d(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]));
  t.world->setTimeStep(o.timestep > 0 ? o.timestep : m->opt.timestep);
  t.world->getConstraintSolver()->setCollisionDetector(
      make_detector(o.collision, geoms.capsules, geoms.plane));
}

// the floor plane, a fixed skeleton of its own
void add_floor(const mjModel* m, const GeomSurvey& geoms, Translation& t) {
  const int floor = geoms.floor;
  SkeletonPtr ground = Skeleton::create("ground");
  BodyNode* body = ground
                       ->createJointAndBodyNodePair<WeldJoint>(nullptr, WeldJoint::Properties(),
                                                               BodyNode::AspectProperties("ground"))
                       .second;
  const Eigen::Isometry3d T = pose(m->geom_pos + 3 * floor, m->geom_quat + 4 * floor);
  const Eigen::Vector3d normal = T.linear().col(2);
  auto shape = std::make_shared<dart::dynamics::PlaneShape>(normal, normal.dot(T.translation()));
  auto* node =
      body->createShapeNodeWith<dart::dynamics::CollisionAspect, dart::dynamics::DynamicsAspect>(
          shape, "floor");
  // DART combines friction by the minimum: the floor takes the largest, each robot shape its own
  node->getDynamicsAspect()->setFrictionCoeff(geoms.max_friction);
  node->getDynamicsAspect()->setRestitutionCoeff(0);
  ground->setMobile(false);
  t.world->addSkeleton(ground);
  t.floor_shape = "floor";
}

// the joints driven by a velocity servo
std::vector<bool> velocity_servo_joints(const mjModel* m) {
  std::vector<bool> servo_joint(m->njnt, false);
  for (int a = 0; a < m->nu; ++a) {
    if (is_velocity_actuator(m, a)) servo_joint[m->actuator_trnid[2 * a]] = true;
  }
  return servo_joint;
}

// a hinge j and the body below it: limits, damping, spring, friction loss
BodyNode* add_hinge_body(Skeleton& robot, BodyNode* parent, const BodyNode::AspectProperties& props,
                         const Eigen::Isometry3d& body_in_parent, const mjModel* m, int j,
                         bool servo, Translation& t) {
  RevoluteJoint::Properties p;
  p.mName = name_of(m, mjOBJ_JOINT, j);
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() =
      Eigen::Vector3d(m->jnt_pos[3 * j], m->jnt_pos[3 * j + 1], m->jnt_pos[3 * j + 2]);
  p.mT_ChildBodyToJoint = at;
  p.mT_ParentBodyToJoint = body_in_parent * at;
  p.mAxis = Eigen::Vector3d(m->jnt_axis[3 * j], m->jnt_axis[3 * j + 1], m->jnt_axis[3 * j + 2]);
  auto* joint = robot.createJointAndBodyNodePair<RevoluteJoint>(parent, p, props).first;
  const int dof = m->jnt_dofadr[j];
  if (m->jnt_limited[j]) {
    joint->setPositionLowerLimit(0, m->jnt_range[2 * j]);
    joint->setPositionUpperLimit(0, m->jnt_range[2 * j + 1]);
    joint->setLimitEnforcement(true);
  }
  joint->setDampingCoefficient(0, m->dof_damping[dof]);
  joint->setSpringStiffness(0, m->jnt_stiffness[j]);
  joint->setRestPosition(0, m->qpos_spring[m->jnt_qposadr[j]]);
  // a servo's friction loss is MuJoCo's carrier of the servo (servo_step.h), not friction
  joint->setCoulombFriction(0, servo ? 0.0 : m->dof_frictionloss[dof]);
  t.hinges.push_back({j, m->jnt_qposadr[j], dof});
  return joint->getChildBodyNode();
}

// body b with the joint to its parent: welded, free (the root) or a hinge
BodyNode* add_body(Skeleton& robot, BodyNode* parent, const mjModel* m, int b,
                   const std::vector<bool>& servo_joint, Translation& t) {
  const std::string name = name_of(m, mjOBJ_BODY, b);
  const Eigen::Isometry3d body_in_parent = pose(m->body_pos + 3 * b, m->body_quat + 4 * b);
  BodyNode::AspectProperties props(name);
  if (m->body_jntnum[b] == 0) {
    WeldJoint::Properties p;
    p.mName = "weld " + name;
    p.mT_ParentBodyToJoint = body_in_parent;
    return robot.createJointAndBodyNodePair<WeldJoint>(parent, p, props).second;
  }
  const int j = m->body_jntadr[b];
  if (m->jnt_type[j] == mjJNT_FREE) {
    FreeJoint::Properties p;
    p.mName = name_of(m, mjOBJ_JOINT, j);
    BodyNode* n = robot.createJointAndBodyNodePair<FreeJoint>(nullptr, p, props).second;
    t.root_joint = j;
    return n;
  }
  return add_hinge_body(robot, parent, props, body_in_parent, m, j, servo_joint[j], t);
}

// mass and inertia about the com, in body axes; the joint's armature about its axis
void set_inertia(BodyNode* n, const mjModel* m, int b) {
  const Eigen::Matrix3d R = pose(m->body_ipos + 3 * b, m->body_iquat + 4 * b).linear();
  Eigen::Matrix3d I = R * Eigen::Vector3d(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
  if (m->body_jntnum[b] == 1 && m->jnt_type[m->body_jntadr[b]] == mjJNT_HINGE) {
    const int j = m->body_jntadr[b];
    const Eigen::Vector3d axis(m->jnt_axis[3 * j], m->jnt_axis[3 * j + 1], m->jnt_axis[3 * j + 2]);
    I += m->dof_armature[m->jnt_dofadr[j]] * axis * axis.transpose();
  }
  n->setInertia(dart::dynamics::Inertia(
      m->body_mass[b],
      Eigen::Vector3d(m->body_ipos[3 * b], m->body_ipos[3 * b + 1], m->body_ipos[3 * b + 2]), I));
}

// geom g's shape (of a type survey_geoms let through)
std::shared_ptr<dart::dynamics::Shape> shape_of_geom(const mjModel* m, int g) {
  const double* s = m->geom_size + 3 * g;
  std::shared_ptr<dart::dynamics::Shape> shape;
  switch (m->geom_type[g]) {
    case mjGEOM_BOX:
      shape =
          std::make_shared<dart::dynamics::BoxShape>(Eigen::Vector3d(2 * s[0], 2 * s[1], 2 * s[2]));
      break;
    case mjGEOM_SPHERE:
      shape = std::make_shared<dart::dynamics::SphereShape>(s[0]);
      break;
    case mjGEOM_CAPSULE:
      shape = std::make_shared<dart::dynamics::CapsuleShape>(s[0], 2 * s[1]);
      break;
    case mjGEOM_CYLINDER:
      shape = std::make_shared<dart::dynamics::CylinderShape>(s[0], 2 * s[1]);
      break;
    case mjGEOM_ELLIPSOID:
      shape = std::make_shared<dart::dynamics::EllipsoidShape>(
          Eigen::Vector3d(2 * s[0], 2 * s[1], 2 * s[2]));
      break;
  }
  return shape;
}

// body b's geoms that can touch the floor, as collision shapes on n
void add_collision_shapes(BodyNode* n, const mjModel* m, int b, int floor, Translation& t) {
  for (int g = m->body_geomadr[b]; g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
    if (!collides(m, g) || (floor >= 0 && !pair_collides(m, g, floor))) continue;
    std::shared_ptr<dart::dynamics::Shape> shape = shape_of_geom(m, g);
    const std::string shape_name = "geom " + std::to_string(g);
    auto* sn =
        n->createShapeNodeWith<dart::dynamics::CollisionAspect, dart::dynamics::DynamicsAspect>(
            shape, shape_name);
    sn->setRelativeTransform(pose(m->geom_pos + 3 * g, m->geom_quat + 4 * g));
    const double mu = m->geom_condim[g] == 1 ? 0.0 : m->geom_friction[3 * g];
    sn->getDynamicsAspect()->setFrictionCoeff(floor >= 0 ? std::max(mu, m->geom_friction[3 * floor])
                                                         : mu);
    sn->getDynamicsAspect()->setRestitutionCoeff(0);
    t.shape_names[g] = shape_name;
  }
}

// the robot: bodies in MuJoCo's order (parents come first), each with its joint, inertia and
// collision shapes
SkeletonPtr build_robot(const mjModel* m, int floor, Translation& t) {
  const std::vector<bool> servo_joint = velocity_servo_joints(m);
  SkeletonPtr robot = Skeleton::create("robot");
  t.body_names.assign(m->nbody, "");
  t.shape_names.assign(m->ngeom, "");
  std::vector<BodyNode*> node(m->nbody, nullptr);
  for (int b = 1; b < m->nbody; ++b) {
    BodyNode* n = add_body(*robot, node[m->body_parentid[b]], m, b, servo_joint, t);
    node[b] = n;
    t.body_names[b] = name_of(m, mjOBJ_BODY, b);
    set_inertia(n, m, b);
    add_collision_shapes(n, m, b, floor, t);
  }
  return robot;
}

// the hexapod's tibias, for the duty factor's contact rule; none in a model that is not the
// hexapod (the backend translates any model it can)
void mark_tibias(const mjModel* m, Translation& t) {
  HexapodLayout h;
  try {
    h = find_hexapod_layout(m);
  } catch (const MujocoError&) {
    return;
  }
  t.floor_z = m->geom_pos[3 * h.floor_geom + 2];
  for (int l = 0; l < kLegs; ++l) {
    for (int g : h.tibia_geoms[l]) t.tibia_geoms.emplace_back(g, l);
  }
}

// actuator a's law as MuJoCo states it, on the simulator's dof
Actuator actuator_law(const mjModel* m, int a, int dof) {
  Actuator act;
  act.dof = dof;
  act.gain = m->actuator_gainprm[mjNGAIN * a];
  if (m->actuator_biastype[a] == mjBIAS_AFFINE) {
    for (int k = 0; k < 3; ++k) act.bias[k] = m->actuator_biasprm[mjNBIAS * a + k];
  }
  act.gear = m->actuator_gear[6 * a];
  act.ctrl_limited = m->actuator_ctrllimited[a];
  act.ctrl_lo = m->actuator_ctrlrange[2 * a];
  act.ctrl_hi = m->actuator_ctrlrange[2 * a + 1];
  act.force_limited = m->actuator_forcelimited[a];
  act.force_lo = m->actuator_forcerange[2 * a];
  act.force_hi = m->actuator_forcerange[2 * a + 1];
  return act;
}

// a velocity actuator becomes DART's servo (robot_dart's set_actuator_types("servo")), with the
// actuator's forcerange as the joint's effort limits. The lab's DART 6.9 clipped a servo's
// command to the velocity limits and enforced no velocity-limit constraint; 6.12 enforces the
// velocity limits with the position limits (one setLimitEnforcement). So the joint's velocity
// limits stay unbounded and step() clips the command to ctrlrange itself: 6.9's behaviour
// (a load beyond the effort can back-drive the joint past its velocity limit)
void make_servo(Skeleton& robot, const mjModel* m, int a, Actuator& act) {
  if (!act.ctrl_limited || !act.force_limited) {
    throw untranslatable("actuator '" + name_of(m, mjOBJ_ACTUATOR, a) +
                         "': a velocity servo needs ctrlrange and forcerange");
  }
  act.servo = true;
  auto* joint = robot.getJoint(name_of(m, mjOBJ_JOINT, m->actuator_trnid[2 * a]));
  joint->setActuatorType(dart::dynamics::Joint::SERVO);
  joint->setVelocityLowerLimit(0, -std::numeric_limits<double>::infinity());
  joint->setVelocityUpperLimit(0, std::numeric_limits<double>::infinity());
  joint->setForceLowerLimit(0, act.force_lo);
  joint->setForceUpperLimit(0, act.force_hi);
}

// the actuators, on the robot's hinges in DART dof order
void add_actuators(const mjModel* m, Skeleton& robot, Translation& t) {
  int dof_of_joint_count = 0;
  std::vector<int> dof_of_joint(m->njnt, -1);
  for (const auto& h : t.hinges) dof_of_joint[h.joint] = dof_of_joint_count++;
  for (int a = 0; a < m->nu; ++a) {
    Actuator act = actuator_law(m, a, dof_of_joint[m->actuator_trnid[2 * a]]);
    if (is_velocity_actuator(m, a)) make_servo(robot, m, a, act);
    t.actuators.push_back(act);
  }
}

class Model final : public DartModel {
 public:
  Model(const mjModel* m, const DartOptions& o)
      : shared_(std::make_shared<Translation>()), t_(*shared_) {
    build(m, o);
  }

  std::unique_ptr<EpisodeSimulator> make_simulator() const override {
    return std::make_unique<DartSimulator>(shared_);
  }
  double timestep() const override { return t_.world->getTimeStep(); }
  std::string collision() const override { return t_.collision; }

  DartBodyFacts body(int b) const override {
    DartBodyFacts f;
    const BodyNode* n = t_.world->getSkeleton("robot")->getBodyNode(t_.body_names.at(b));
    if (!n) throw std::invalid_argument("body " + std::to_string(b) + " is not in the robot");
    const auto& inertia = n->getInertia();
    f.mass = inertia.getMass();
    for (int k = 0; k < 3; ++k) f.com[k] = inertia.getLocalCOM()[k];
    const Eigen::Matrix3d moment = inertia.getMoment();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) f.inertia[3 * r + c] = moment(r, c);
    return f;
  }

  DartJointFacts joint(int j) const override {
    const auto* joint = t_.world->getSkeleton("robot")->getJoint(name_of(t_.m, mjOBJ_JOINT, j));
    const auto* revolute = dynamic_cast<const RevoluteJoint*>(joint);
    if (!revolute) throw std::invalid_argument("joint " + std::to_string(j) + " is not a hinge");
    DartJointFacts f;
    f.lower = revolute->getPositionLowerLimit(0);
    f.upper = revolute->getPositionUpperLimit(0);
    f.limited = revolute->areLimitsEnforced();
    f.velocity_lower = revolute->getVelocityLowerLimit(0);
    f.velocity_upper = revolute->getVelocityUpperLimit(0);
    f.damping = revolute->getDampingCoefficient(0);
    for (int k = 0; k < 3; ++k) f.axis[k] = revolute->getAxis()[k];
    return f;
  }

 private:
  void build(const mjModel* m, const DartOptions& o);
  std::shared_ptr<Translation> shared_;
  Translation& t_;
};

void Model::build(const mjModel* m, const DartOptions& o) {
  t_.m = m;
  t_.collision = o.collision;
  t_.root_body = check_bodies_and_joints(m);
  check_actuators(m);
  const GeomSurvey geoms = survey_geoms(m);

  // the world and the robot are made under the lock (g_world_mutex: ODE's global set-up)
  std::lock_guard lock(g_world_mutex);
  create_world(m, o, geoms, t_);
  if (geoms.floor >= 0) add_floor(m, geoms, t_);
  SkeletonPtr robot = build_robot(m, geoms.floor, t_);
  t_.world->addSkeleton(robot);
  mark_tibias(m, t_);
  add_actuators(m, *robot, t_);
}

}  // namespace
}  // namespace ruda

// the module's one entry point (dlsym'd by engine/dart_loader.cc); errors travel as text, with
// kind 1 for an untranslatable model or option and 2 for anything else
extern "C" __attribute__((visibility("default"))) ruda::DartModel* ruda_dart_make_model(
    const mjModel* m, const ruda::DartOptions* options, std::string* error, int* kind) {
  try {
    return new ruda::Model(m, *options);
  } catch (const std::invalid_argument& e) {
    *error = e.what();
    *kind = 1;
  } catch (const std::exception& e) {
    *error = e.what();
    *kind = 2;
  }
  return nullptr;
}
