#pragma once
/// How sure the odometry is: an extended Kalman filter over the chassis' planar pose in odom and
/// the motion model's own errors, in the form of robot_localization's ekf_node (predict from the
/// motion, update from the measurements that come: the IMUs' heading, external_pose).
///
/// State: x, y (m), yaw (rad) of base_link in odom, and the motion model's relative errors along
/// and across the body, e_along and e_across (dimensionless: the true step is the model's step
/// d = (d_along, d_across) in base_link plus (e_along d_along, e_across |d|)). Why the errors and
/// not the rates as states: the motion models' errors are biases that persist over a trial (a
/// friction model that does not know the pegs is wrong the same way for a minute: the drift
/// study), so a white-noise rate gives a covariance that grows as the square root of the time
/// while the error grows with the travel; carried as states, the covariance grows with the
/// travel. They are considered, not estimated (a Schmidt-Kalman update): an external pose moves
/// the pose and its covariance but not the errors, since a fix that moves the frame (the first
/// motion-capture pose) would otherwise be read as a model error and scale all motion after.
/// Pure: no allocation, no clock.

#include <Eigen/Core>

namespace snake_dc::controller {

/// The filter's noise, from the drift study (docs/performance.md "Odometry": the covariance).
struct PoseFilterParams {
  double along_error = 0.5;       ///< prior sigma of e_along (the model's relative error along the body)
  double across_error = 0.5;      ///< prior sigma of e_across (sideways, relative to the step's length)
  double error_walk = 0.01;       ///< e_along / e_across random walk, 1/sqrt(s): the terrain changes
  double step_noise = 0.01;       ///< white position noise per metre of travel, m/sqrt(m)
  double heading_noise = 2e-3;    ///< the IMUs' heading random walk, rad/sqrt(s) (about 1 degree per minute)
  double initial_heading = 1e-3;  ///< sigma of yaw at the start, rad (odom is where base_link starts)
  /// sigma of x and y from the start on, m: the chassis from the measured shape against the true
  /// one (the gait's sway, the links' offsets); no motion removes it.
  double position_floor = 0.05;
};

class PoseFilter {
 public:
  using State = Eigen::Matrix<double, 5, 1>;       ///< x, y, yaw, e_along, e_across
  using Covariance = Eigen::Matrix<double, 5, 5>;  ///< of State
  enum Index { kX = 0, kY = 1, kYaw = 2, kAlong = 3, kAcross = 4 };

  explicit PoseFilter(PoseFilterParams params = {});

  /// Starts at the origin of odom with heading `yaw` (rad): position to position_floor, the
  /// model's errors at their prior.
  void reset(double yaw);
  /// The motion model's step over `dt` (s): `along`, `across` in base_link at the step's start
  /// (m), the heading change `dyaw` (rad, from the IMUs). Non-finite input or dt < 0: ignored.
  void predict(double along, double across, double dyaw, double dt);
  /// An external pose of base_link in odom (m, m, rad) with its covariance (x, y, yaw; zero: a
  /// sure fix, the pose becomes it); false (nothing changes) if a value is not finite or the
  /// covariance is not positive semi-definite.
  bool update_pose(const Eigen::Vector3d& pose, const Eigen::Matrix3d& covariance);

  const State& state() const { return x_; }
  const Covariance& covariance() const { return p_; }
  /// Squared Mahalanobis distance of a planar position (m, odom) from the estimate's.
  double position_distance2(const Eigen::Vector2d& position) const;

 private:
  PoseFilterParams params_;
  State x_ = State::Zero();
  Covariance p_ = Covariance::Zero();
};

}  // namespace snake_dc::controller
