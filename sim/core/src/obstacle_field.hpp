#pragma once
// The planar worlds' obstacles as one immobile DART skeleton (pegs as capsules, rocks as boxes),
// and the culling that keeps only those near the body in the collision
// group: DART updates every collision object each step, and a 100-peg field otherwise costs
// ~0.3 us per peg per step. Internal to the simulator core.

#include <dart/collision/CollisionGroup.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>

#include <Eigen/Core>
#include <vector>

#include "snake_dc/sim/world_config.hpp"

namespace snake_dc::sim::detail {

class ObstacleField {
 public:
  ObstacleField(const std::vector<Obstacle>& obstacles, double obstacle_friction);

  dart::dynamics::SkeletonPtr skeleton() const { return skeleton_; }
  /// Puts the obstacles within reach of the body's bounding box into `group` and takes the rest out.
  void cull(const std::vector<dart::dynamics::BodyNode*>& bodies, dart::collision::CollisionGroup& group);

 private:
  dart::dynamics::SkeletonPtr skeleton_;
  std::vector<const dart::dynamics::ShapeNode*> nodes_;
  std::vector<char> active_;
  std::vector<Eigen::Vector3d> centres_;
  std::vector<double> reach_;  ///< bounding radius, m
};

}  // namespace snake_dc::sim::detail
