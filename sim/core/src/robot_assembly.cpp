#include "robot_assembly.hpp"

#include <dart/dynamics/CapsuleShape.hpp>
#include <dart/dynamics/CylinderShape.hpp>
#include <dart/dynamics/RevoluteJoint.hpp>
#include <dart/dynamics/SphereShape.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/utils/urdf/urdf.hpp>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>

#include "snake_dc/sim/snake_simulator.hpp"

namespace snake_dc::sim::detail {

namespace dd = dart::dynamics;

double RobotAssembly::length() const {
  double total = 0.0;
  for (double l : body_lengths) total += l;
  return total;
}

RobotAssembly assemble_robot(const std::string& urdf, const WorldConfig& world, bool planar, double torque_limit) {
  RobotAssembly r;
  dart::utils::DartLoader loader;
  r.snake = loader.parseSkeleton(dart::common::Uri::createFromPath(std::filesystem::absolute(urdf).string()));
  if (!r.snake) throw SimulatorError("cannot load the robot model '" + urdf + "'");
  r.snake->setName("sea_snake");

  // Collision and friction: capsules (ODE's robust primitive) covering each body's cylinder.
  for (std::size_t i = 0; i < r.snake->getNumBodyNodes(); ++i) {
    dd::BodyNode* bn = r.snake->getBodyNode(i);
    double length = 0.064;
    for (std::size_t k = 0; k < bn->getNumShapeNodes(); ++k)
      if (auto cyl = std::dynamic_pointer_cast<dd::CylinderShape>(bn->getShapeNode(k)->getShape()))
        length = cyl->getHeight();
    bn->removeAllShapeNodes();
    dd::ShapePtr shape;
    if (length > 2 * kBodyRadius)
      shape = std::make_shared<dd::CapsuleShape>(kBodyRadius, length - 2 * kBodyRadius);
    else
      shape = std::make_shared<dd::SphereShape>(kBodyRadius);
    auto* node = bn->createShapeNodeWith<dd::VisualAspect, dd::CollisionAspect, dd::DynamicsAspect>(shape);
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = Eigen::Vector3d(length / 2, 0, 0);
    tf.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    node->setRelativeTransform(tf);
    if (planar) {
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
    r.bodies.push_back(bn);
    r.body_lengths.push_back(length);
  }

  // Joints: every revolute joint is a module; in planar worlds the dorsal (y-axis) ones are welded.
  for (std::size_t i = 1; i < r.bodies.size(); ++i) {
    dd::BodyNode* bn = r.bodies[i];
    auto* rev = dynamic_cast<dd::RevoluteJoint*>(bn->getParentJoint());
    if (rev == nullptr) throw SimulatorError("robot model: joint of body " + bn->getName() + " is not revolute");
    SimulatedModule m;
    m.command.id = static_cast<std::uint16_t>(i);
    m.command.mode = modules::ModuleMode::kHold;
    m.command.torque_limit = torque_limit;
    const bool dorsal = std::abs(rev->getAxis().z()) < 0.5;
    if (planar && dorsal) {
      // changeParentJointType() does not keep the joint's placement: restore it.
      const Eigen::Isometry3d from_parent = rev->getTransformFromParentBodyNode();
      const Eigen::Isometry3d from_child = rev->getTransformFromChildBodyNode();
      const std::string joint_name = rev->getName();
      auto* weld = bn->changeParentJointType<dd::WeldJoint>();
      weld->setName(joint_name);
      weld->setTransformFromParentBodyNode(from_parent);
      weld->setTransformFromChildBodyNode(from_child);
    } else {
      rev->setLimitEnforcement(true);  // damping and friction: the simulator's joint parameters
      m.joint = rev;
    }
    r.modules.push_back(m);
  }
  return r;
}

}  // namespace snake_dc::sim::detail
