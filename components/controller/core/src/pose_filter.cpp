#include "snake_dc/controller/pose_filter.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace snake_dc::controller {

PoseFilter::PoseFilter(PoseFilterParams params) : params_(params) { reset(0.0); }

void PoseFilter::reset(double yaw) {
  x_ = State::Zero();
  x_[kYaw] = yaw;
  p_ = Covariance::Zero();
  p_(kX, kX) = p_(kY, kY) = params_.position_floor * params_.position_floor;
  p_(kYaw, kYaw) = params_.initial_heading * params_.initial_heading;
  p_(kAlong, kAlong) = params_.along_error * params_.along_error;
  p_(kAcross, kAcross) = params_.across_error * params_.across_error;
}

void PoseFilter::predict(double along, double across, double dyaw, double dt) {
  if (!std::isfinite(along) || !std::isfinite(across) || !std::isfinite(dyaw) || !std::isfinite(dt) || dt < 0.0) return;
  const double length = std::hypot(along, across);
  const double c = std::cos(x_[kYaw]), s = std::sin(x_[kYaw]);
  // The true step in base_link: the model's plus its relative errors.
  const double b_along = along * (1.0 + x_[kAlong]), b_across = across + x_[kAcross] * length;
  Covariance f = Covariance::Identity();
  f(kX, kYaw) = -s * b_along - c * b_across;
  f(kY, kYaw) = c * b_along - s * b_across;
  f(kX, kAlong) = c * along;
  f(kY, kAlong) = s * along;
  f(kX, kAcross) = -s * length;
  f(kY, kAcross) = c * length;
  x_[kX] += c * b_along - s * b_across;
  x_[kY] += s * b_along + c * b_across;
  x_[kYaw] += dyaw;
  p_ = f * p_ * f.transpose();
  const double position = params_.step_noise * params_.step_noise * length;
  p_(kX, kX) += position;
  p_(kY, kY) += position;
  p_(kYaw, kYaw) += params_.heading_noise * params_.heading_noise * dt;
  const double walk = params_.error_walk * params_.error_walk * dt;
  p_(kAlong, kAlong) += walk;
  p_(kAcross, kAcross) += walk;
}

bool PoseFilter::update_pose(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance) {
  if (!pose.allFinite() || !covariance.allFinite()) return false;
  const Eigen::Matrix3d r = 0.5 * (covariance + covariance.transpose());
  const Eigen::LDLT<Eigen::Matrix3d> r_ldlt(r);
  if (r_ldlt.info() != Eigen::Success || !r_ldlt.isPositive() || (r_ldlt.vectorD().array() < 0.0).any()) return false;
  // H = [I3 0]: the pose's own entries.
  Eigen::Vector3d innovation = pose - x_.head<3>();
  innovation[2] = std::remainder(innovation[2], 2.0 * M_PI);
  const Eigen::Matrix3d s = p_.topLeftCorner<3, 3>() + r;
  if (Eigen::LLT<Eigen::Matrix3d>(s).info() != Eigen::Success) return false;  // a sure fix of a sure pose
  Eigen::Matrix<double, 5, 3> k = p_.leftCols<3>() * s.inverse();
  k.bottomRows<2>().setZero();  // Schmidt: the model's errors are considered, not updated
  x_ += k * innovation;
  Covariance i_kh = Covariance::Identity();
  i_kh.leftCols<3>() -= k;
  p_ = i_kh * p_ * i_kh.transpose() + k * r * k.transpose();  // Joseph form: right for any gain
  return true;
}

double PoseFilter::position_distance2(const Eigen::Vector2d& position) const {
  const Eigen::Vector2d e = position - x_.head<2>();
  const Eigen::Matrix2d p = p_.topLeftCorner<2, 2>();
  const Eigen::LDLT<Eigen::Matrix2d> ldlt(p);
  if (ldlt.info() != Eigen::Success || p.determinant() <= 0.0) return e.isZero() ? 0.0 : INFINITY;
  return e.dot(ldlt.solve(e));
}

}  // namespace snake_dc::controller
