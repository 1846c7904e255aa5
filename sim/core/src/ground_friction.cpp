#include "ground_friction.hpp"

#include <cmath>

namespace snake_dc::sim::detail {

std::vector<FrictionPoint> make_friction_points(const std::vector<dart::dynamics::BodyNode*>& bodies,
                                                const std::vector<double>& body_lengths) {
  std::vector<FrictionPoint> points;
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    for (double f : {0.25, 0.75}) {
      FrictionPoint p;
      p.body = bodies[i];
      p.offset = Eigen::Vector3d(f * body_lengths[i], 0, 0);
      p.normal_force = 0.5 * bodies[i]->getMass() * kGravity;
      p.anchor = (p.body->getWorldTransform() * p.offset).head<2>();
      points.push_back(p);
    }
  }
  return points;
}

void apply_ground_friction(std::vector<FrictionPoint>& points, double mu_axial, double mu_lateral, double stiffness,
                           double damping) {
  for (auto& f : points) {
    const Eigen::Isometry3d& tf = f.body->getWorldTransform();
    const Eigen::Vector2d p = (tf * f.offset).head<2>();
    const Eigen::Vector2d v = f.body->getLinearVelocity(f.offset).head<2>();
    Eigen::Vector2d axial = tf.linear().col(0).head<2>();
    if (axial.norm() < 1e-9) axial = Eigen::Vector2d::UnitX();
    axial.normalize();
    const Eigen::Vector2d normal(-axial.y(), axial.x());
    Eigen::Vector2d force = Eigen::Vector2d::Zero();
    const double limits[2] = {mu_axial * f.normal_force, mu_lateral * f.normal_force};
    const Eigen::Vector2d axes[2] = {axial, normal};
    for (int k = 0; k < 2; ++k) {
      const double d = (p - f.anchor).dot(axes[k]);
      double component = -stiffness * d - damping * v.dot(axes[k]);
      if (std::abs(component) > limits[k]) {
        component = std::copysign(limits[k], component);
        // Slide the anchor so the spring alone carries the limit force.
        f.anchor += (d + component / stiffness) * axes[k];
      }
      force += component * axes[k];
    }
    f.body->addExtForce(Eigen::Vector3d(force.x(), force.y(), 0.0), f.offset, false, true);
  }
}

}  // namespace snake_dc::sim::detail
