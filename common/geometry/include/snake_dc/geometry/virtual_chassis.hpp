#pragma once
/// The virtual chassis of a snake (Rollinson and Choset, "Virtual chassis for snake robots",
/// IROS 2011; CMU's unifiedVC): a body frame from the shape alone. Its origin is the mean of the
/// module positions; its x axis the shape's first principal axis (pointing toward the head), y the
/// second, z = x cross y. `previous` keeps the axes from flipping between calls, as unifiedVC's
/// lastVC does. Our links chain along +x, so x (not unifiedVC's z) is the long axis.

#include <Eigen/Core>
#include <vector>

namespace snake_dc::geometry {

/// A body frame in the frame the points were given in.
struct ChassisFrame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< columns: the chassis' x, y, z axes
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();        ///< m
  Eigen::Vector3d spread = Eigen::Vector3d::Zero();        ///< singular values along x, y, z, m
};

/// The virtual chassis of `points` (head first, at least 2). Without `previous`, x points toward
/// the head (the first point) and y is the SVD's; with it, neither x nor y turns by more than 90
/// degrees from the previous frame's. No allocation for up to kMaxChassisPoints points.
ChassisFrame virtual_chassis(const std::vector<Eigen::Vector3d>& points, const ChassisFrame* previous = nullptr);
inline constexpr int kMaxChassisPoints = 128;

/// A serial chain of revolute joints from link 0 (the head): joint i turns link i + 1 about
/// `axes[i]` (unit, in link i's frame) at `joint_origins[i]` (m, link i's frame, no rotation:
/// the SEA Snake's URDF), and module i's IMU sits at `module_centres[i]` (m, link i + 1's frame).
struct ChainModel {
  std::vector<Eigen::Vector3d> joint_origins, axes, module_centres;
  std::size_t size() const { return axes.size(); }
};

/// Where a chain's modules are for joint angles `q` (rad), in link 0's frame.
struct ChainPose {
  std::vector<Eigen::Vector3d> module_positions;  ///< m
  std::vector<Eigen::Matrix3d> link_rotations;    ///< link i + 1's axes
};

/// Forward kinematics of `chain` at `q` (one angle per joint; throws std::invalid_argument if not).
ChainPose chain_pose(const ChainModel& chain, const std::vector<double>& q);
/// The same into `out`, reusing its storage (no allocation once it has held this chain's pose).
void chain_pose(const ChainModel& chain, const std::vector<double>& q, ChainPose& out);

}  // namespace snake_dc::geometry
