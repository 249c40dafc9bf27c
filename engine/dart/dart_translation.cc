// The DART module's translation: an mjModel as a DART world, one concern at a time (translate
// puts them in order). Baseline x86-64 only (dart_translation.h).
#include "engine/dart/dart_translation.h"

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
#include "engine/hexapod.h"
#include "engine/mujoco_model.h"
#include "engine/servo.h"

namespace ruda::dart_module {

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

namespace {

// the collision detector by name; each is checked against the shapes the model uses
std::shared_ptr<dart::collision::CollisionDetector> make_detector(const std::string& name,
                                                                  bool capsules, bool plane) {
  if (name == "ode") return dart::collision::OdeCollisionDetector::create();
  if (name == "bullet") return dart::collision::BulletCollisionDetector::create();
  check_dart_collision(name);  // fcl or dart from here
  // measured (docs/engines.md): FCL turns capsules into spheres and planes into thin boxes on the
  // wrong axis; DART's own detector handles boxes and spheres only
  if (capsules || plane) {
    throw std::invalid_argument("collision detector '" + name +
                                "' does not support this model's capsules or floor plane "
                                "(use ode or bullet)");
  }
  if (name == "fcl") return dart::collision::FCLCollisionDetector::create();
  return dart::collision::DARTCollisionDetector::create();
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
      make_detector(o.collision, geoms.capsules, geoms.plane && o.floor == "plane"));
}

// the floor, a fixed skeleton of its own: the model's plane, or the lab's box below it (10 m
// wide, 0.1 m thick, its top face on the plane: robot_dart's add_floor). Bullet keeps a sliding
// box on a box floor (1.1 mm deep after 1 s) and lets it sink into a plane (75 mm, docs/engines.md)
void add_floor(const mjModel* m, const GeomSurvey& geoms, const DartOptions& o, Translation& t) {
  constexpr double kBoxWidth = 10.0, kBoxThickness = 0.1;
  const int floor = geoms.floor;
  SkeletonPtr ground = Skeleton::create("ground");
  BodyNode* body = ground
                       ->createJointAndBodyNodePair<WeldJoint>(nullptr, WeldJoint::Properties(),
                                                               BodyNode::AspectProperties("ground"))
                       .second;
  const Eigen::Isometry3d T = pose(m->geom_pos + 3 * floor, m->geom_quat + 4 * floor);
  const Eigen::Vector3d normal = T.linear().col(2);
  std::shared_ptr<dart::dynamics::Shape> shape;
  if (o.floor == "box") {
    shape = std::make_shared<dart::dynamics::BoxShape>(
        Eigen::Vector3d(kBoxWidth, kBoxWidth, kBoxThickness));
    Eigen::Isometry3d below = T;
    below.translation() -= normal * (kBoxThickness / 2);
    body->getParentJoint()->setTransformFromParentBodyNode(below);
  } else {
    shape = std::make_shared<dart::dynamics::PlaneShape>(normal, normal.dot(T.translation()));
  }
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

}  // namespace

void translate(const mjModel* m, const DartOptions& o, Translation& t) {
  t.m = m;
  t.collision = o.collision;
  check_dart_floor(o.floor);
  t.floor = o.floor;
  t.root_body = check_bodies_and_joints(m);
  check_actuators(m);
  const GeomSurvey geoms = survey_geoms(m);

  // the world and the robot are made under the lock (g_world_mutex: ODE's global set-up)
  std::lock_guard lock(g_world_mutex);
  create_world(m, o, geoms, t);
  if (geoms.floor >= 0) add_floor(m, geoms, o, t);
  SkeletonPtr robot = build_robot(m, geoms.floor, t);
  t.world->addSkeleton(robot);
  mark_tibias(m, t);
  add_actuators(m, *robot, t);
}
}  // namespace ruda::dart_module
