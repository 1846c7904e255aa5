#include "snake_dc/controller/body_odometry.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace snake_dc::controller {

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

BodyOdometry::BodyOdometry(geometry::ChainModel chain, OdometryParams params)
    : chain_(std::move(chain)), params_(params) {}

void BodyOdometry::reset() {
  started_ = false;
  pose_ = internal_ = BodyPose{};
  last_offsets_.clear();
  head_position_.setZero();
  correction_yaw_ = 0.0;
  correction_shift_.setZero();
}

bool BodyOdometry::update(double time, const std::vector<double>& q,
                          const std::vector<std::array<double, 4>>& orientations) {
  const std::size_t n = chain_.size();
  if (q.size() != n || orientations.size() != n || n < 2) return false;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(q[i])) return false;
    for (double v : orientations[i])
      if (!std::isfinite(v)) return false;
  }
  if (started_ && !(time > pose_.time)) return false;
  const geometry::ChainPose shape = geometry::chain_pose(chain_, q);

  // The head's attitude, as each module's IMU and the chain say.
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const auto& o = orientations[i];
    const Eigen::Quaterniond module(o[3], o[0], o[1], o[2]);
    sum += module.normalized().toRotationMatrix() * shape.link_rotations[i].transpose();
  }
  const Eigen::Matrix3d head = nearest_rotation(sum);

  std::vector<Eigen::Vector3d> points = shape.module_positions;
  points.insert(points.begin(), Eigen::Vector3d::Zero());  // the head link itself
  chassis_ = geometry::virtual_chassis(points, started_ ? &chassis_ : nullptr);

  std::vector<Eigen::Vector3d> offsets(n);
  for (std::size_t i = 0; i < n; ++i) offsets[i] = head * shape.module_positions[i];
  const double dt = started_ ? time - pose_.time : 0.0;
  if (started_) {
    // The head's ground-plane velocity v at which the friction forces of the modules in contact
    // balance: sum_i F_i = 0, F_i = -(mu_t t t^T + mu_n n n^T) u_i / |u_i|, u_i = v + w_i the
    // module's velocity. Iteratively reweighted least squares from the no-slip solution.
    double lowest = offsets[0].z();
    for (const auto& o : offsets) lowest = std::min(lowest, o.z());
    struct Contact {
      Eigen::Matrix2d friction;  // mu_t t t^T + mu_n n n^T, mu_t = 1
      Eigen::Vector2d w;         // the module's velocity relative to the head's origin, m/s
    };
    std::vector<Contact> contacts;
    for (std::size_t i = 0; i < n; ++i) {
      if (offsets[i].z() > lowest + params_.contact_height) continue;  // lifted: no weight on it
      const Eigen::Vector3d along = head * shape.link_rotations[i].col(0);
      Eigen::Vector2d t(along.x(), along.y());
      if (t.norm() < 1e-6) continue;  // a link standing upright
      t.normalize();
      const Eigen::Vector2d nrm(-t.y(), t.x());
      contacts.push_back({t * t.transpose() + params_.friction_ratio * nrm * nrm.transpose(),
                          ((offsets[i] - last_offsets_[i]) / dt).head<2>()});
    }
    Eigen::Vector2d v = Eigen::Vector2d::Zero();
    constexpr double kSpeedFloor = 1e-4;  // m/s: below it a module counts as sticking
    for (int iteration = 0; iteration < 12 && !contacts.empty(); ++iteration) {
      Eigen::Matrix2d a = 1e-9 * Eigen::Matrix2d::Identity();
      Eigen::Vector2d b = Eigen::Vector2d::Zero();
      for (const auto& c : contacts) {
        const Eigen::Matrix2d weighted = c.friction / std::max(kSpeedFloor, (v + c.w).norm());
        a += weighted;
        b -= weighted * c.w;
      }
      v = a.ldlt().solve(b);
    }
    head_position_.head<2>() += v * dt;
  }
  last_offsets_ = offsets;

  const Eigen::Matrix3d rotation = head * chassis_.rotation;
  Eigen::Vector3d position = head_position_ + head * chassis_.origin;
  if (!started_) {
    // odom's origin: where base_link starts (ground-plane), the IMUs' gravity-aligned axes.
    head_position_.head<2>() -= position.head<2>();
    position.head<2>().setZero();
    internal_ = BodyPose{};
    last_yaw_ = std::atan2(rotation(1, 0), rotation(0, 0));
    internal_.heading = last_yaw_;
  } else {
    const double yaw = std::atan2(rotation(1, 0), rotation(0, 0));
    internal_.heading += std::remainder(yaw - last_yaw_, 2.0 * M_PI);
    last_yaw_ = yaw;
    internal_.linear_velocity = rotation.transpose() * (position - last_position_) / dt;
    const Eigen::AngleAxisd turn(last_rotation_.transpose() * rotation);
    internal_.angular_velocity = turn.axis() * turn.angle() / dt;
    internal_.distance += (position - last_position_).head<2>().norm();
  }
  internal_.time = time;
  internal_.position = position;
  internal_.orientation = Eigen::Quaterniond(rotation);
  last_rotation_ = rotation;
  last_position_ = position;
  started_ = true;
  pose_ = corrected(internal_);
  return true;
}

void BodyOdometry::correct(const Eigen::Vector2d& position, double heading) {
  if (!started_) return;
  // The correction maps the internal estimate onto the given pose: yaw first, then the shift.
  correction_yaw_ = heading - internal_.heading;
  const Eigen::Rotation2Dd turn(correction_yaw_);
  correction_shift_ = position - turn * internal_.position.head<2>();
  pose_ = corrected(internal_);
}

BodyPose BodyOdometry::corrected(const BodyPose& p) const {
  if (correction_yaw_ == 0.0 && correction_shift_.isZero()) return p;
  BodyPose out = p;
  const Eigen::Rotation2Dd turn(correction_yaw_);
  out.position.head<2>() = turn * p.position.head<2>() + correction_shift_;
  out.orientation = Eigen::AngleAxisd(correction_yaw_, Eigen::Vector3d::UnitZ()) * p.orientation;
  out.heading = p.heading + correction_yaw_;
  return out;  // velocities are in base_link and the path length is the body's own: unchanged
}

}  // namespace snake_dc::controller
