#include "snake_dc/geometry/virtual_chassis.hpp"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <stdexcept>

namespace snake_dc::geometry {

namespace {
/// The frame from the points' centred coordinates (rows); Matrix is a fixed-capacity type for the
/// usual sizes (on the stack: no allocation) and a dynamic one beyond.
template <class Matrix>
ChassisFrame frame_of(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& origin,
                      const ChassisFrame* previous) {
  const auto n = static_cast<Eigen::Index>(points.size());
  Matrix centred(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) centred.row(i) = (points[static_cast<std::size_t>(i)] - origin).transpose();
  const Eigen::JacobiSVD<Matrix> svd(centred, Eigen::ComputeFullV);  // V is 3 x 3: thin is full
  Eigen::Vector3d x = svd.matrixV().col(0), y = svd.matrixV().col(1);
  if (previous) {
    if (x.dot(previous->rotation.col(0)) < 0) x = -x;
    if (y.dot(previous->rotation.col(1)) < 0) y = -y;
  } else if (x.dot(centred.row(0).transpose()) < 0) {
    x = -x;  // toward the head
  }
  ChassisFrame f;
  f.origin = origin;
  f.rotation.col(0) = x;
  f.rotation.col(1) = y;
  f.rotation.col(2) = x.cross(y);
  f.spread = svd.singularValues().template head<3>();
  return f;
}
}  // namespace

ChassisFrame virtual_chassis(const std::vector<Eigen::Vector3d>& points, const ChassisFrame* previous) {
  const auto n = static_cast<Eigen::Index>(points.size());
  if (n < 2) throw std::invalid_argument("virtual_chassis: needs at least 2 points, got " + std::to_string(n));
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  for (const auto& p : points) origin += p;
  origin /= static_cast<double>(n);
  if (n <= kMaxChassisPoints)
    return frame_of<Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kMaxChassisPoints, 3>>(points, origin,
                                                                                                     previous);
  return frame_of<Eigen::MatrixXd>(points, origin, previous);
}

ChainPose chain_pose(const ChainModel& chain, const std::vector<double>& q) {
  ChainPose pose;
  chain_pose(chain, q, pose);
  return pose;
}

void chain_pose(const ChainModel& chain, const std::vector<double>& q, ChainPose& out) {
  if (chain.axes.size() != q.size() || chain.joint_origins.size() != q.size() ||
      chain.module_centres.size() != q.size())
    throw std::invalid_argument("chain_pose: " + std::to_string(q.size()) + " angles for a chain of " +
                                std::to_string(chain.axes.size()) + " joints");
  out.link_rotations.resize(q.size());
  out.module_positions.resize(q.size());
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < q.size(); ++i) {
    p += r * chain.joint_origins[i];
    r = r * Eigen::AngleAxisd(q[i], chain.axes[i]).toRotationMatrix();
    out.link_rotations[i] = r;
    out.module_positions[i] = p + r * chain.module_centres[i];
  }
}

}  // namespace snake_dc::geometry
