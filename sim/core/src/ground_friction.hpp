#pragma once
// Planar worlds' ground friction: per body, two stiction anchors (a spring-damper to a point that
// slides only when the force exceeds mu N), anisotropic along and across the body. True static
// friction without ground contacts in DART's LCP. Internal to the simulator core.

#include <dart/dynamics/BodyNode.hpp>

#include <Eigen/Core>
#include <vector>

namespace snake_dc::sim::detail {

constexpr double kGravity = 9.81;  ///< m/s²

/// One anchor: where on its body it pulls, where it is anchored, and the weight it carries.
struct FrictionPoint {
  dart::dynamics::BodyNode* body = nullptr;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< body frame
  Eigen::Vector2d anchor = Eigen::Vector2d::Zero();  ///< world xy
  double normal_force = 0.0;                         ///< N
};

/// Two anchors per body, at a quarter and three quarters of its length, each carrying half its
/// weight, anchored where they are now.
std::vector<FrictionPoint> make_friction_points(const std::vector<dart::dynamics::BodyNode*>& bodies,
                                                const std::vector<double>& body_lengths);

/// Adds each anchor's force for the next step and slides anchors whose force hit its limit
/// (mu_axial along the body, mu_lateral across it).
void apply_ground_friction(std::vector<FrictionPoint>& points, double mu_axial, double mu_lateral, double stiffness,
                           double damping);

}  // namespace snake_dc::sim::detail
