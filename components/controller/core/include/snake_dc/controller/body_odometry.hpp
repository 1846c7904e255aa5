#pragma once
/// Where the body is and where it heads, from the joint angles and the modules' IMUs alone (no
/// ground truth): nav_msgs/Odometry's pose of base_link in odom.
/// - base_link is the virtual chassis (geometry::virtual_chassis: Rollinson and Choset) of the
///   modules' positions by forward kinematics;
/// - its attitude: the head link's, as every module's IMU orientation composed with the chain's
///   forward kinematics says (the chordal mean over the modules, projected onto SO(3)), times the
///   chassis' attitude in the head's frame; heading = the chassis x axis' yaw. Roll and pitch are
///   the IMUs' (gravity); yaw drifts as theirs does;
/// - its position: the quasi-static force balance of anisotropic Coulomb friction on flat ground
///   (the model of Hu et al., "The mechanics of slithering locomotion", PNAS 2009): each sample,
///   the translation rate at which the friction forces of the modules in contact (those within
///   contact_height of the lowest) sum to zero, each module's force against its ground-plane
///   velocity with coefficient mu across / mu along = friction_ratio; solved by iteratively
///   reweighted least squares, integrated. friction_ratio -> infinity is the lateral no-slip
///   constraint. Obstacles that push the body are not in it; the drift against ground truth per
///   gait and terrain is in docs/performance.md "Odometry".
/// odom is the IMUs' gravity-aligned frame, its origin where base_link started.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "snake_dc/geometry/virtual_chassis.hpp"

namespace snake_dc::controller {

/// The estimate at one sample.
struct BodyPose {
  double time = 0.0;                                                ///< s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< base_link in odom, m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< base_link in odom
  double heading = 0.0;                                             ///< yaw of base_link's x, rad, unwrapped
  Eigen::Vector3d linear_velocity = Eigen::Vector3d::Zero();        ///< in base_link, m/s
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< in base_link, rad/s
  double distance = 0.0;                                            ///< path length of base_link, m
};

/// The ground the odometry assumes.
struct OdometryParams {
  double friction_ratio = 3.0;  ///< mu across / mu along the body (the outdoor skin: 0.3 / 0.1)
  double contact_height =
      0.005;  ///< modules within this of the lowest carry weight, m (docs/performance.md "Odometry")
};

class BodyOdometry {
 public:
  explicit BodyOdometry(geometry::ChainModel chain, OdometryParams params = {});

  /// One sample at `time` (s, increasing): joint angles (rad, chain order) and each module's IMU
  /// orientation (world from module, x y z w). Returns false (nothing changes) when the sizes do
  /// not fit the chain or a value is not finite.
  bool update(double time, const std::vector<double>& q, const std::vector<std::array<double, 4>>& orientations);
  const BodyPose& pose() const { return pose_; }
  bool started() const { return started_; }
  /// Starts again: the next sample is the origin.
  void reset();
  /// An external pose of base_link in odom (motion capture, a localisation): from now on the
  /// estimate is the odometry's motion carried from this pose (planar: position in the ground
  /// plane, m, and heading, rad). Ignored before the first sample.
  void correct(const Eigen::Vector2d& position, double heading);

 private:
  geometry::ChainModel chain_;
  OdometryParams params_;
  bool started_ = false;
  BodyPose internal_;                                           // the odometry's own estimate
  BodyPose pose_;                                               // internal_ through the external correction
  double correction_yaw_ = 0.0;                                 // rad
  Eigen::Vector2d correction_shift_ = Eigen::Vector2d::Zero();  // m
  BodyPose corrected(const BodyPose& p) const;
  geometry::ChassisFrame chassis_;                           // in the head's frame, the last
  std::vector<Eigen::Vector3d> last_offsets_;                // module positions minus the head's, world axes
  Eigen::Vector3d head_position_ = Eigen::Vector3d::Zero();  // the head link's origin, odom
  Eigen::Matrix3d last_rotation_ = Eigen::Matrix3d::Identity();
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  double last_yaw_ = 0.0;
};

/// The rotation nearest (Frobenius) to `m`.
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m);

}  // namespace snake_dc::controller
