#pragma once
/// The controller's odometry on the robot's topics: controller::BodyOdometry fed by the HAL's
/// joint states and module IMUs, the chain read from the latched robot_description (the URDF
/// the simulator publishes, or a robot_state_publisher's).
///   subscribes  robot_description  std_msgs/String (reliable, transient local)
///               joint_states       sensor_msgs/JointState
///               imu                snake_msgs/ImuArray (the sample with the joint state's stamp)
///               external_pose      geometry_msgs/PoseWithCovarianceStamped (optional: motion capture,
///                                  a localisation): base_link in odom (frame_id "odom"); each one
///                                  updates the pose filter with its x, y, yaw covariance (all
///                                  zero: a sure fix) (BodyOdometry::correct); others,
///                                  non-finite ones and those before the first sample are refused
///                                  and counted
///   publishes   odom               nav_msgs/Odometry: pose of base_link (the virtual chassis) in
///                                  odom, twist in base_link; the pose's covariance
///                                  the filter's (x, y, yaw; z, roll, pitch fixed), twist's 0
///               /tf                odom -> base_link, both every `period` s of stamp time
/// Runs from configure to cleanup, whatever the lifecycle state (a robot pushed while inactive
/// still moves). Threads: the DDS listener threads, under its own mutex.

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "snake_dc/controller/body_odometry.hpp"
#include "snake_dc/runtime/dds_participant.hpp"

namespace snake_dc::controller {

class OdometryPublisher {
 public:
  /// `resolve` turns a relative topic name into the node's; `period` in s of stamp time.
  OdometryPublisher(runtime::DdsParticipant& participant, const std::function<std::string(const std::string&)>& resolve,
                    double period, OdometryParams params = {});
  ~OdometryPublisher();
  OdometryPublisher(const OdometryPublisher&) = delete;
  OdometryPublisher& operator=(const OdometryPublisher&) = delete;

  /// The estimate so far (nullopt before the chain and the first matched sample).
  std::optional<BodyPose> pose() const;
  /// External poses taken, and refused (not in odom, not finite, before the odometry runs).
  std::uint64_t external_poses() const;
  std::uint64_t rejected_external_poses() const;
  /// Why there is no odometry ("" when there is): no robot_description yet, or what was wrong with it.
  std::string problem() const;

 private:
  struct Endpoints;
  void on_sample();  // under mutex_
  mutable std::mutex mutex_;
  std::unique_ptr<BodyOdometry> odometry_;
  std::string problem_ = "no robot_description received";
  double period_;
  OdometryParams params_;
  double last_published_ = -1e300;
  std::int64_t joint_stamp_ = -1, imu_stamp_ = -2, used_stamp_ = -3;
  std::uint64_t external_poses_ = 0, rejected_external_poses_ = 0;
  std::vector<double> positions_, efforts_;  // the last joint state's, chain order
  std::vector<std::array<double, 4>> orientations_;
  std::unique_ptr<Endpoints> endpoints_;
};

}  // namespace snake_dc::controller
