#include "snake_dc/geometry/body_attitude.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace snake_dc::geometry {

namespace {

/// Rows 2 of the rotation matrix of q: R20, R21, R22.
Eigen::Vector3d third_row(const Eigen::Vector4d& q) {
  const double x = q[0], y = q[1], z = q[2], w = q[3];
  return {2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y)};
}

}  // namespace

double link_roll(const Eigen::Vector4d& q) { return std::asin(std::clamp(third_row(q)[1], -1.0, 1.0)); }

double link_twist(const Eigen::Vector4d& q) {
  const Eigen::Vector3d r = third_row(q);
  return std::atan2(r[1], r[2]);
}

double body_heading(const std::vector<Eigen::Vector3d>& link_positions) {
  const std::size_t n = link_positions.size();
  if (n < 2) return 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : link_positions) mean += p.head<2>();
  mean /= static_cast<double>(n);
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  for (const auto& p : link_positions) {
    const Eigen::Vector2d d = p.head<2>() - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(covariance);
  Eigen::Vector2d axis = solver.eigenvectors().col(1);  // the larger eigenvalue's
  // Toward the head: the head half's centre lies ahead of the tail half's.
  Eigen::Vector2d head = Eigen::Vector2d::Zero(), tail = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) (i < n / 2 ? head : tail) += link_positions[i].head<2>();
  if (axis.dot(head / static_cast<double>(n / 2) - tail / static_cast<double>(n - n / 2)) < 0) axis = -axis;
  return std::atan2(axis.y(), axis.x());
}

double angle_step(double previous, double now) { return std::remainder(now - previous, 2.0 * M_PI); }

}  // namespace snake_dc::geometry
