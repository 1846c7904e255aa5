#include "snake_dc/sim/snake_simulator.hpp"

#include <dart/collision/ode/ode.hpp>
#include <ode/odeinit.h>
#include <dart/dart.hpp>
#include <dart/utils/urdf/urdf.hpp>

#include <algorithm>
#include <mutex>
#include <cmath>
#include <filesystem>

#include "snake_dc/modules/module_faults.hpp"

namespace snake_dc::sim {

namespace dd = dart::dynamics;

namespace {

constexpr double kGravity = 9.81;
constexpr double kBodyRadius = 0.0255;  // m, from the URDF's cylinders

struct Module {
  dd::Joint* joint = nullptr;  // null when welded (dorsal joints of a planar world)
  modules::SeaActuatorState actuator;
  modules::RawCommand command;     // last valid command
  double temperature = 30.0;
  std::uint32_t faults = 0;
};

struct FrictionPoint {
  dd::BodyNode* body = nullptr;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // body frame
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  // world xy
  double normal_force = 0.0;                         // N
};

double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

}  // namespace

struct SnakeSimulator::Impl {
  dart::simulation::WorldPtr world;
  dd::SkeletonPtr snake;
  dd::SkeletonPtr obstacles;
  std::vector<dd::BodyNode*> bodies;
  std::vector<double> body_lengths;
  std::vector<Module> modules;
  std::vector<FrictionPoint> friction;
  std::mt19937_64 noise;
  modules::FeedbackFrame feedback_sample;                 // the sample of step feedback_step
  std::uint64_t feedback_step = ~std::uint64_t{0};
  bool planar = true;
  // Obstacles are kept out of the world and only the ones near the body are in the collision
  // group (see cull_obstacles): DART updates every collision object each step, so a 100-peg
  // field otherwise costs ~0.3 us per peg per step.
  std::vector<const dd::ShapeNode*> obstacle_nodes;
  std::vector<char> obstacle_active;
  std::vector<Eigen::Vector3d> obstacle_centres;
  std::vector<double> obstacle_reach;  // bounding radius, m
  std::vector<std::pair<int, Eigen::Vector3d>> pushes;  // applied during the next step

  void cull_obstacles() {
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const auto* b : bodies) {
      const Eigen::Vector2d p = b->getWorldTransform().translation().head<2>();
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    constexpr double kMargin = 0.3;  // m: far more than the body moves between culls
    auto group = world->getConstraintSolver()->getCollisionGroup();
    for (std::size_t i = 0; i < obstacle_nodes.size(); ++i) {
      const Eigen::Vector2d c = obstacle_centres[i].head<2>();
      const double r = obstacle_reach[i] + kMargin;
      const bool near = c.x() > lo.x() - r && c.x() < hi.x() + r && c.y() > lo.y() - r && c.y() < hi.y() + r;
      if (near && !obstacle_active[i]) group->addShapeFrame(obstacle_nodes[i]);
      if (!near && obstacle_active[i]) group->removeShapeFrame(obstacle_nodes[i]);
      obstacle_active[i] = near;
    }
  }
};

bool SnakeSimulator::planar() const { return impl_->planar; }
int SnakeSimulator::module_count() const { return static_cast<int>(impl_->modules.size()); }

SnakeSimulator::~SnakeSimulator() = default;

namespace {
/// A coefficient above any skin's: with DART's min() rule the snake's own coefficients apply.
constexpr double kUnboundedFriction = 100.0;
}  // namespace

namespace {
/// ODE's per-thread collision data for the calling thread (the component builds the world in
/// one thread and steps it in another).
void ensure_ode_thread_data() {
  thread_local const bool allocated = dAllocateODEDataForThread(dAllocateMaskAll) != 0;
  if (!allocated) throw SimulatorError("ODE could not allocate its per-thread data");
}
}  // namespace

SnakeSimulator::SnakeSimulator(const WorldConfig& world, const SimParams& params)
    : impl_(std::make_unique<Impl>()), world_(world), params_(params), start_(world.start) {
  Impl& s = *impl_;
  s.planar = world.terrain != Terrain::kRockPile;
  s.noise.seed(params.noise_seed != 0 ? params.noise_seed : world.seed * 7919 + 3);
  obstacles_ = place_obstacles(world);

  dart::utils::DartLoader loader;
  s.snake = loader.parseSkeleton(
      dart::common::Uri::createFromPath(std::filesystem::absolute(params.robot_urdf).string()));
  if (!s.snake) throw SimulatorError("cannot load the robot model '" + params.robot_urdf + "'");
  s.snake->setName("sea_snake");

  // Collision and friction: capsules (ODE's robust primitive) covering each body's cylinder.
  for (std::size_t i = 0; i < s.snake->getNumBodyNodes(); ++i) {
    dd::BodyNode* bn = s.snake->getBodyNode(i);
    double length = 0.064;
    for (std::size_t k = 0; k < bn->getNumShapeNodes(); ++k)
      if (auto cyl = std::dynamic_pointer_cast<dd::CylinderShape>(bn->getShapeNode(k)->getShape()))
        length = cyl->getHeight();
    bn->removeAllShapeNodes();
    dd::ShapePtr shape;
    if (length > 2 * kBodyRadius) shape = std::make_shared<dd::CapsuleShape>(kBodyRadius, length - 2 * kBodyRadius);
    else shape = std::make_shared<dd::SphereShape>(kBodyRadius);
    auto* node = bn->createShapeNodeWith<dd::VisualAspect, dd::CollisionAspect, dd::DynamicsAspect>(shape);
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = Eigen::Vector3d(length / 2, 0, 0);
    tf.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    node->setRelativeTransform(tf);
    if (s.planar) {
      node->getDynamicsAspect()->setFrictionCoeff(world.obstacle_friction);  // vs pegs; ground: anchors
    } else {
      // 3D: the skin's anisotropic friction on every contact (DART takes the smaller coefficient
      // of the two shapes per direction, and the first direction from the shape that sets one):
      // ground_friction along the body axis (the capsule's z), lateral_friction across it.
      auto* dynamics = node->getDynamicsAspect();
      dynamics->setPrimaryFrictionCoeff(world.ground_friction);
      dynamics->setSecondaryFrictionCoeff(world.lateral_friction);
      dynamics->setFirstFrictionDirection(Eigen::Vector3d::UnitZ());
      dynamics->setFirstFrictionDirectionFrame(node);
    }
    s.bodies.push_back(bn);
    s.body_lengths.push_back(length);
  }

  // Joints: every revolute joint is a module; in planar worlds the dorsal (y-axis) ones are welded.
  for (std::size_t i = 1; i < s.bodies.size(); ++i) {
    dd::BodyNode* bn = s.bodies[i];
    auto* rev = dynamic_cast<dd::RevoluteJoint*>(bn->getParentJoint());
    if (rev == nullptr) throw SimulatorError("robot model: joint of body " + bn->getName() + " is not revolute");
    Module m;
    m.command.id = static_cast<std::uint16_t>(i);
    m.command.mode = modules::ModuleMode::kHold;
    m.command.torque_limit = params.actuator.torque_limit;
    const bool dorsal = std::abs(rev->getAxis().z()) < 0.5;
    if (s.planar && dorsal) {
      // changeParentJointType() does not keep the joint's placement: restore it.
      const Eigen::Isometry3d from_parent = rev->getTransformFromParentBodyNode();
      const Eigen::Isometry3d from_child = rev->getTransformFromChildBodyNode();
      const std::string joint_name = rev->getName();
      auto* weld = bn->changeParentJointType<dd::WeldJoint>();
      weld->setName(joint_name);
      weld->setTransformFromParentBodyNode(from_parent);
      weld->setTransformFromChildBodyNode(from_child);
    } else {
      rev->setLimitEnforcement(true);
      rev->setDampingCoefficient(0, 0.0);
      m.joint = rev;
    }
    s.modules.push_back(m);
  }

  // Start pose: head at (x, y), body laid straight behind it. Random poses come from the seed.
  std::mt19937_64 pose_rng((world.start.seed != 0 ? world.start.seed : world.seed) * 104729 + 11);
  auto body_length = 0.0;
  for (double l : s.body_lengths) body_length += l;
  auto clear_of_pegs = [&](const StartPose& p, std::string* why) {
    const Eigen::Vector2d head(p.x, p.y);
    const Eigen::Vector2d tail = head - body_length * Eigen::Vector2d(std::cos(p.heading), std::sin(p.heading));
    for (const auto& o : obstacles_) {
      if (o.radius <= 0) continue;
      const double d = segment_distance(Eigen::Vector2d(o.x, o.y), head, tail) - o.radius - kBodyRadius;
      if (d < p.clearance) {
        if (why) *why = "start pose (x " + std::to_string(p.x) + ", y " + std::to_string(p.y) + ", heading " +
                        std::to_string(p.heading) + ") intersects the peg at (" + std::to_string(o.x) + ", " +
                        std::to_string(o.y) + "): clearance " + std::to_string(d) + " m < " +
                        std::to_string(p.clearance) + " m";
        return false;
      }
    }
    return true;
  };
  if (start_.random) {
    std::uniform_real_distribution<double> ux(start_.start_region.x_min, start_.start_region.x_max),
        uy(start_.start_region.y_min, start_.start_region.y_max), uh(-M_PI, M_PI);
    bool found = false;
    for (int tries = 0; tries < 2000 && !found; ++tries) {
      start_.x = ux(pose_rng);
      start_.y = uy(pose_rng);
      start_.heading = uh(pose_rng);
      found = clear_of_pegs(start_, nullptr);
    }
    if (!found) throw SimulatorError("no start pose clear of the pegs in start.region after 2000 draws (seed " +
                                     std::to_string(world.seed) + ")");
  }
  if (params.pose_jitter > 0) {
    // A jittered pose must stay clear of the pegs too: redraw (from the noise stream, so still
    // deterministic) until it is, as an experimenter would re-place the robot.
    std::normal_distribution<double> j(0.0, params.pose_jitter);
    const StartPose drawn = start_;
    for (int tries = 0; tries < 100; ++tries) {
      start_ = drawn;
      start_.x += j(s.noise);
      start_.y += j(s.noise);
      start_.heading += 2.0 * j(s.noise);  // 1 cm of jitter ~ 0.02 rad
      if (clear_of_pegs(start_, nullptr)) break;
    }
  }
  std::string why;
  if (!clear_of_pegs(start_, &why)) throw SimulatorError(why);

  const double yaw = start_.heading + M_PI;  // body x points to the tail
  if (s.planar) {
    auto* root = s.bodies[0]->changeParentJointType<dd::PlanarJoint>();
    root->setName("root");
    root->setXYPlane();
    Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
    lift.translation().z() = kBodyRadius;
    root->setTransformFromParentBodyNode(lift);
    root->setPositions(Eigen::Vector3d(start_.x, start_.y, yaw));
  } else {
    auto* root = dynamic_cast<dd::FreeJoint*>(s.bodies[0]->getParentJoint());
    if (root == nullptr) root = s.bodies[0]->changeParentJointType<dd::FreeJoint>();
    root->setName("root");
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = Eigen::Vector3d(start_.x, start_.y, world.rocks.size_max + kBodyRadius + 0.01);
    tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    root->setPositions(dd::FreeJoint::convertToPositions(tf));
  }
  s.snake->enableSelfCollisionCheck();
  s.snake->disableAdjacentBodyCheck();

  // Planar ground friction: two anchor points per body, each carrying half its weight.
  if (s.planar) {
    for (std::size_t i = 0; i < s.bodies.size(); ++i) {
      for (double f : {0.25, 0.75}) {
        FrictionPoint p;
        p.body = s.bodies[i];
        p.offset = Eigen::Vector3d(f * s.body_lengths[i], 0, 0);
        p.normal_force = 0.5 * s.bodies[i]->getMass() * kGravity;
        p.anchor = (p.body->getWorldTransform() * p.offset).head<2>();
        s.friction.push_back(p);
      }
    }
  }

  // Obstacles: one immobile skeleton.
  s.obstacles = dd::Skeleton::create("obstacles");
  for (const auto& o : obstacles_) {
    const std::string name = (o.radius > 0 ? "peg_" : "rock_") + std::to_string(s.obstacle_nodes.size());
    dd::WeldJoint::Properties joint;
    joint.mName = name + "_joint";
    auto pair = s.obstacles->createJointAndBodyNodePair<dd::WeldJoint>(
        nullptr, joint, dd::BodyNode::AspectProperties(name));
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = Eigen::Vector3d(o.x, o.y, o.z);
    dd::ShapePtr shape;
    if (o.radius > 0) {
      const double h = 2.0 * o.z;
      shape = std::make_shared<dd::CapsuleShape>(o.radius, std::max(0.0, h));
    } else {
      tf.linear() = (Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(o.pitch, Eigen::Vector3d::UnitY()) *
                     Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitX())).toRotationMatrix();
      shape = std::make_shared<dd::BoxShape>(Eigen::Vector3d(o.sx, o.sy, o.sz));
    }
    pair.first->setTransformFromParentBodyNode(tf);
    auto* node = pair.second->createShapeNodeWith<dd::VisualAspect, dd::CollisionAspect, dd::DynamicsAspect>(shape);
    node->getDynamicsAspect()->setFrictionCoeff(world.obstacle_friction);
    s.obstacle_nodes.push_back(node);
    s.obstacle_centres.push_back(tf.translation());
    s.obstacle_reach.push_back(o.radius > 0 ? o.radius : 0.5 * Eigen::Vector3d(o.sx, o.sy, o.sz).norm());
  }
  s.obstacle_active.assign(s.obstacle_nodes.size(), 0);
  if (!s.planar) {
    dd::WeldJoint::Properties joint;
    joint.mName = "ground_joint";
    auto pair = s.obstacles->createJointAndBodyNodePair<dd::WeldJoint>(
        nullptr, joint, dd::BodyNode::AspectProperties("ground"));
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation().z() = -0.05;
    pair.first->setTransformFromParentBodyNode(tf);
    auto* node = pair.second->createShapeNodeWith<dd::VisualAspect, dd::CollisionAspect, dd::DynamicsAspect>(
        std::make_shared<dd::BoxShape>(Eigen::Vector3d(40, 40, 0.1)));
    node->getDynamicsAspect()->setFrictionCoeff(kUnboundedFriction);  // the skin's coefficients apply
  }
  s.obstacles->setMobile(false);

  s.world = dart::simulation::World::create("snake_dc");
  s.world->setTimeStep(params.physics_step);
  s.world->setGravity(Eigen::Vector3d(0, 0, -kGravity));
  {
    // ODE's initialisation (dInitODE2 inside DART's detector) is not thread safe, and a thread
    // that steps a world needs ODE's per-thread data (the component builds the world on one
    // thread and steps it on another). Two worlds stepped concurrently in one process are still
    // not safe with DART 6.12's ODE detector: snake_experiment runs workers as processes.
    static std::mutex ode_init;
    std::lock_guard<std::mutex> lock(ode_init);
    s.world->getConstraintSolver()->setCollisionDetector(dart::collision::OdeCollisionDetector::create());
    ensure_ode_thread_data();
  }
  s.world->addSkeleton(s.snake);
  if (!s.planar) {  // the ground is always in the collision group
    const auto* ground = s.obstacles->getBodyNode(s.obstacles->getNumBodyNodes() - 1)->getShapeNode(0);
    s.world->getConstraintSolver()->getCollisionGroup()->addShapeFrame(ground);
  }

  // Motors start where the joints are, holding.
  for (auto& m : s.modules) {
    const double q = m.joint ? m.joint->getPosition(0) : 0.0;
    m.actuator.motor_angle = q;
    m.command.position = q;
  }
}

int SnakeSimulator::apply_commands(const std::vector<modules::RawCommand>& commands) {
  int rejected = 0;
  for (const auto& c : commands) {
    const bool valid = c.id >= 1 && c.id <= impl_->modules.size() && std::isfinite(c.position) &&
                       std::isfinite(c.velocity) && std::isfinite(c.torque_limit) && c.torque_limit > 0 &&
                       static_cast<int>(c.mode) <= 2;
    if (!valid) {
      ++rejected;
      if (c.id >= 1 && c.id <= impl_->modules.size())
        impl_->modules[c.id - 1].faults |= modules::kFaultCommandRejected;
      continue;
    }
    impl_->modules[c.id - 1].command = c;
  }
  rejected_ += static_cast<std::uint64_t>(rejected);
  return rejected;
}

void SnakeSimulator::step() {
  Impl& s = *impl_;
  ensure_ode_thread_data();
  const double dt = params_.physics_step;
  s.snake->clearExternalForces();
  for (auto& m : s.modules) {
    if (!m.joint) continue;
    modules::SeaActuatorParams p = params_.actuator;
    p.torque_limit = std::min(p.torque_limit, m.command.torque_limit);
    const bool limp = m.command.mode == modules::ModuleMode::kLimp;
    const double velocity = m.command.mode == modules::ModuleMode::kPosition ? m.command.velocity : 0.0;
    const double q = m.joint->getPosition(0), dq = m.joint->getVelocity(0);
    double motor = 0.0;
    const double tau = modules::step_actuator(p, m.actuator, m.command.position, velocity, limp, q, dq, dt, &motor);
    m.joint->setForce(0, tau);
    // Winding heats with torque squared and cools toward 25 deg C.
    m.temperature += dt * (0.02 * motor * motor - 0.01 * (m.temperature - 25.0));
    if (std::abs(motor) >= p.torque_limit) m.faults |= modules::kFaultTorqueLimit;
  }
  for (auto& f : s.friction) {
    // Stiction anchor: a spring-damper to a point that only slides when the force exceeds mu N.
    const Eigen::Isometry3d& tf = f.body->getWorldTransform();
    const Eigen::Vector2d p = (tf * f.offset).head<2>();
    const Eigen::Vector2d v = f.body->getLinearVelocity(f.offset).head<2>();
    Eigen::Vector2d axial = tf.linear().col(0).head<2>();
    if (axial.norm() < 1e-9) axial = Eigen::Vector2d::UnitX();
    axial.normalize();
    const Eigen::Vector2d normal(-axial.y(), axial.x());
    Eigen::Vector2d force = Eigen::Vector2d::Zero();
    const double limits[2] = {world_.ground_friction * f.normal_force, world_.lateral_friction * f.normal_force};
    const Eigen::Vector2d axes[2] = {axial, normal};
    for (int k = 0; k < 2; ++k) {
      const double d = (p - f.anchor).dot(axes[k]);
      double component = -params_.anchor_stiffness * d - params_.anchor_damping * v.dot(axes[k]);
      if (std::abs(component) > limits[k]) {
        component = std::copysign(limits[k], component);
        // Slide the anchor so the spring alone carries the limit force.
        f.anchor += (d + component / params_.anchor_stiffness) * axes[k];
      }
      force += component * axes[k];
    }
    f.body->addExtForce(Eigen::Vector3d(force.x(), force.y(), 0.0), f.offset, false, true);
  }
  for (const auto& [link, force] : s.pushes)
    s.bodies[static_cast<std::size_t>(link)]->addExtForce(force, Eigen::Vector3d(s.body_lengths[static_cast<std::size_t>(link)] / 2, 0, 0), false, true);
  s.pushes.clear();
  if (steps_ % 50 == 0) s.cull_obstacles();
  s.world->step();
  time_ += dt;
  ++steps_;
}

void SnakeSimulator::push(int link, const Eigen::Vector3d& force) {
  impl_->bodies.at(static_cast<std::size_t>(link));  // range check now, not in step()
  impl_->pushes.emplace_back(link, force);
}

void SnakeSimulator::feedback(modules::FeedbackFrame& out) {
  Impl& s = *impl_;
  // One sensor sample per physics step: reading again (a lockstep re-send, idle feedback while
  // paused) returns the same sample and draws no noise, so the trajectory does not depend on how
  // often the world was read.
  if (s.feedback_step == steps_) {
    out = s.feedback_sample;
    return;
  }
  out.sequence = steps_;
  out.stamp_ns = static_cast<std::int64_t>(std::llround(time_ * 1e9));
  out.modules.resize(s.modules.size());
  std::normal_distribution<double> angle_noise(0.0, params_.angle_noise > 0 ? params_.angle_noise : 1.0);
  std::normal_distribution<double> torque_noise(0.0, params_.torque_noise > 0 ? params_.torque_noise : 1.0);
  for (std::size_t i = 0; i < s.modules.size(); ++i) {
    Module& m = s.modules[i];
    modules::RawFeedback& f = out.modules[i];
    f.id = static_cast<std::uint16_t>(i + 1);
    const double q = m.joint ? m.joint->getPosition(0) : 0.0;
    double measured = q;
    if (params_.angle_noise > 0) measured += angle_noise(s.noise);
    if (params_.encoder_resolution > 0) measured = std::round(measured / params_.encoder_resolution) * params_.encoder_resolution;
    double deflection = m.joint ? m.actuator.motor_angle - q : 0.0;
    if (params_.torque_noise > 0) deflection += torque_noise(s.noise) / params_.actuator.spring_stiffness;
    f.output_angle = measured;
    f.spring_deflection = deflection;
    f.motor_angle = m.joint ? m.actuator.motor_angle : 0.0;
    f.velocity = m.joint ? m.joint->getVelocity(0) : 0.0;
    f.temperature = m.temperature;
    f.fault_flags = m.faults;
    m.faults = 0;
  }
  s.feedback_sample = out;
  s.feedback_step = steps_;
}

BodyTruth SnakeSimulator::body() const {
  const Impl& s = *impl_;
  BodyTruth t;
  double mass = 0.0;
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    const auto& tf = s.bodies[i]->getWorldTransform();
    t.link_positions.push_back(tf.translation());
    const Eigen::Quaterniond q(tf.linear());
    t.link_orientations.emplace_back(q.x(), q.y(), q.z(), q.w());
    // Geometric centre: the mean of the bodies' centres (the paper's measure).
    t.geometric_center += tf * Eigen::Vector3d(s.body_lengths[i] / 2, 0, 0);
    t.center_velocity += s.bodies[i]->getLinearVelocity(Eigen::Vector3d(s.body_lengths[i] / 2, 0, 0));
    mass += s.bodies[i]->getMass();
  }
  t.geometric_center /= static_cast<double>(s.bodies.size());
  t.center_velocity /= static_cast<double>(s.bodies.size());
  t.contact_count = s.world->getLastCollisionResult().getNumContacts();
  return t;
}

double SnakeSimulator::kinetic_energy() const { return impl_->snake->computeKineticEnergy(); }

}  // namespace snake_dc::sim

namespace snake_dc::sim {

std::vector<std::string> SnakeSimulator::contact_pairs() const {
  std::vector<std::string> out;
  for (const auto& c : impl_->world->getLastCollisionResult().getContacts()) {
    auto name = [](const dart::collision::CollisionObject* o) {
      const auto* shape_frame = o->getShapeFrame();
      const auto* node = dynamic_cast<const dd::ShapeNode*>(shape_frame);
      return node ? node->getBodyNodePtr()->getName() : shape_frame->getName();
    };
    out.push_back(name(c.collisionObject1) + " <-> " + name(c.collisionObject2));
  }
  return out;
}

std::size_t SnakeSimulator::contact_count() const {
  return impl_->world->getLastCollisionResult().getNumContacts();
}

std::size_t SnakeSimulator::self_contact_count() const {
  std::size_t n = 0;
  const auto* snake = impl_->snake.get();
  auto on_snake = [snake](const dart::collision::CollisionObject* o) {
    const auto* node = dynamic_cast<const dd::ShapeNode*>(o->getShapeFrame());
    return node && node->getSkeleton().get() == snake;
  };
  for (const auto& c : impl_->world->getLastCollisionResult().getContacts())
    n += on_snake(c.collisionObject1) && on_snake(c.collisionObject2);
  return n;
}

std::vector<double> SnakeSimulator::joint_positions() const {
  std::vector<double> q;
  for (const auto& m : impl_->modules) q.push_back(m.joint ? m.joint->getPosition(0) : 0.0);
  return q;
}

}  // namespace snake_dc::sim
