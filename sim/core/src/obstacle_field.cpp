#include "obstacle_field.hpp"

#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/CapsuleShape.hpp>
#include <dart/dynamics/WeldJoint.hpp>

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

namespace snake_dc::sim::detail {
namespace {

namespace dd = dart::dynamics;

/// Culling margin around the body's bounding box, m: far more than the body moves between culls.
constexpr double kCullMargin = 0.3;

}  // namespace

ObstacleField::ObstacleField(const std::vector<Obstacle>& obstacles, double obstacle_friction)
    : skeleton_(dd::Skeleton::create("obstacles")) {
  for (const auto& o : obstacles) {
    const std::string name = (o.radius > 0 ? "peg_" : "rock_") + std::to_string(nodes_.size());
    dd::WeldJoint::Properties joint;
    joint.mName = name + "_joint";
    auto pair =
        skeleton_->createJointAndBodyNodePair<dd::WeldJoint>(nullptr, joint, dd::BodyNode::AspectProperties(name));
    Eigen::Isometry3d tf = Eigen::Isometry3d::Identity();
    tf.translation() = Eigen::Vector3d(o.x, o.y, o.z);
    dd::ShapePtr shape;
    if (o.radius > 0) {
      const double h = 2.0 * o.z;
      shape = std::make_shared<dd::CapsuleShape>(o.radius, std::max(0.0, h));
    } else {
      tf.linear() =
          (Eigen::AngleAxisd(o.yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(o.pitch, Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(o.roll, Eigen::Vector3d::UnitX()))
              .toRotationMatrix();
      shape = std::make_shared<dd::BoxShape>(Eigen::Vector3d(o.sx, o.sy, o.sz));
    }
    pair.first->setTransformFromParentBodyNode(tf);
    auto* node = pair.second->createShapeNodeWith<dd::VisualAspect, dd::CollisionAspect, dd::DynamicsAspect>(shape);
    node->getDynamicsAspect()->setFrictionCoeff(obstacle_friction);
    nodes_.push_back(node);
    centres_.push_back(tf.translation());
    reach_.push_back(o.radius > 0 ? o.radius : 0.5 * Eigen::Vector3d(o.sx, o.sy, o.sz).norm());
  }
  active_.assign(nodes_.size(), 0);
  skeleton_->setMobile(false);
}

void ObstacleField::cull(const std::vector<dd::BodyNode*>& bodies, dart::collision::CollisionGroup& group) {
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
  for (const auto* b : bodies) {
    const Eigen::Vector2d p = b->getWorldTransform().translation().head<2>();
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const Eigen::Vector2d c = centres_[i].head<2>();
    const double r = reach_[i] + kCullMargin;
    const bool near = c.x() > lo.x() - r && c.x() < hi.x() + r && c.y() > lo.y() - r && c.y() < hi.y() + r;
    if (near && !active_[i]) group.addShapeFrame(nodes_[i]);
    if (!near && active_[i]) group.removeShapeFrame(nodes_[i]);
    active_[i] = near;
  }
}

}  // namespace snake_dc::sim::detail
