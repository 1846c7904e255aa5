#include "snake_dc/controller/odometry_publisher.hpp"

#include <cmath>

#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/robot_model/urdf_chain.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/ImuArrayPubSubTypes.h"
#include "std_msgs/msg/StringPubSubTypes.h"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"

namespace snake_dc::controller {

using namespace snake_dc::runtime;

namespace {
constexpr double kZVariance = 1e-4;     // m^2: the body's height above odom's plane, from the shape
constexpr double kTiltVariance = 1e-4;  // rad^2: roll and pitch from the IMUs' gravity (about 0.6 degrees)
}  // namespace

struct OdometryPublisher::Endpoints {
  Publisher<nav_msgs::msg::OdometryPubSubType> odom;
  Publisher<tf2_msgs::msg::TFMessagePubSubType> tf;
  std::unique_ptr<Subscription<std_msgs::msg::StringPubSubType>> description;
  std::unique_ptr<Subscription<sensor_msgs::msg::JointStatePubSubType>> joint_states;
  std::unique_ptr<Subscription<snake_msgs::msg::ImuArrayPubSubType>> imu;
  std::unique_ptr<Subscription<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>> external_pose;
  nav_msgs::msg::Odometry odom_msg;
  tf2_msgs::msg::TFMessage tf_msg;
  Endpoints(DdsParticipant& p, const std::function<std::string(const std::string&)>& resolve)
      : odom(p, topic_to_dds(resolve("odom")), QosProfile::sensor_data()),
        tf(p, topic_to_dds("/tf"), QosProfile{true, false, 100}) {}
};

OdometryPublisher::OdometryPublisher(DdsParticipant& participant,
                                     const std::function<std::string(const std::string&)>& resolve, double period,
                                     OdometryParams params)
    : period_(period), params_(params), endpoints_(std::make_unique<Endpoints>(participant, resolve)) {
  Endpoints& e = *endpoints_;
  e.description = std::make_unique<Subscription<std_msgs::msg::StringPubSubType>>(
      participant, topic_to_dds(resolve("robot_description")), QosProfile::latched(),
      [this](const std_msgs::msg::String& m, const auto&) {
        std::lock_guard<std::mutex> lock(mutex_);
        try {
          odometry_ =
              std::make_unique<BodyOdometry>(robot_model::read_urdf_chain(m.data(), "robot_description"), params_);
          problem_.clear();
        } catch (const std::exception& ex) {
          odometry_.reset();
          problem_ = ex.what();
        }
      });
  e.joint_states = std::make_unique<Subscription<sensor_msgs::msg::JointStatePubSubType>>(
      participant, topic_to_dds(resolve("joint_states")), QosProfile::sensor_data(),
      [this](const sensor_msgs::msg::JointState& js, const auto&) {
        std::lock_guard<std::mutex> lock(mutex_);
        joint_stamp_ = to_ns(js.header().stamp());
        positions_ = js.position();
        efforts_ = js.effort();
        on_sample();
      });
  e.imu = std::make_unique<Subscription<snake_msgs::msg::ImuArrayPubSubType>>(
      participant, topic_to_dds(resolve("imu")), QosProfile::sensor_data(),
      [this](const snake_msgs::msg::ImuArray& m, const auto&) {
        std::lock_guard<std::mutex> lock(mutex_);
        imu_stamp_ = to_ns(m.header().stamp());
        orientations_.resize(m.imus().size());
        for (std::size_t i = 0; i < m.imus().size(); ++i) {
          const auto& o = m.imus()[i].orientation();
          orientations_[i] = {o.x(), o.y(), o.z(), o.w()};
        }
        on_sample();
      });
  e.external_pose = std::make_unique<Subscription<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType>>(
      participant, topic_to_dds(resolve("external_pose")), QosProfile::reliable_default(),
      [this](const geometry_msgs::msg::PoseWithCovarianceStamped& m, const auto&) {
        const auto& p = m.pose().pose().position();
        const auto& q = m.pose().pose().orientation();
        const Eigen::Quaterniond rotation(q.w(), q.x(), q.y(), q.z());
        std::lock_guard<std::mutex> lock(mutex_);
        // Only poses of base_link in odom, finite, with a unit quaternion, once the odometry runs.
        const bool ok = m.header().frame_id() == "odom" && std::isfinite(p.x()) && std::isfinite(p.y()) &&
                        rotation.coeffs().allFinite() && std::abs(rotation.norm() - 1.0) < 1e-3 && odometry_ &&
                        odometry_->started();
        if (!ok) {
          ++rejected_external_poses_;
          return;
        }
        const Eigen::Vector3d x_axis = rotation * Eigen::Vector3d::UnitX();
        // x, y and yaw of ROS's row-major 6x6 (x y z roll pitch yaw); all zero: not given, a sure fix.
        const auto& c = m.pose().covariance();
        constexpr int kRows[3] = {0, 1, 5};
        Eigen::Matrix3d covariance;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) covariance(i, j) = c[static_cast<std::size_t>(kRows[i] * 6 + kRows[j])];
        if (!odometry_->correct({p.x(), p.y()}, std::atan2(x_axis.y(), x_axis.x()), covariance)) {
          ++rejected_external_poses_;
          return;
        }
        ++external_poses_;
      });
}

OdometryPublisher::~OdometryPublisher() {
  // Readers first: a callback in progress finishes before the rest goes.
  if (endpoints_) {
    endpoints_->external_pose.reset();
    endpoints_->imu.reset();
    endpoints_->joint_states.reset();
    endpoints_->description.reset();
  }
}

std::optional<BodyPose> OdometryPublisher::pose() const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!odometry_ || !odometry_->started()) return std::nullopt;
  return odometry_->pose();
}

std::uint64_t OdometryPublisher::external_poses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return external_poses_;
}

std::uint64_t OdometryPublisher::rejected_external_poses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return rejected_external_poses_;
}

std::string OdometryPublisher::problem() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return problem_;
}

void OdometryPublisher::on_sample() {
  // One update per stamp, once both halves of it are in.
  if (!odometry_ || joint_stamp_ != imu_stamp_ || joint_stamp_ == used_stamp_) return;
  used_stamp_ = joint_stamp_;
  const double t = static_cast<double>(joint_stamp_) * 1e-9;
  // A joint state without efforts (or not one per joint) moves the odometry without held links.
  if (!odometry_->update(t, positions_, orientations_,
                         efforts_.size() == positions_.size() ? efforts_ : std::vector<double>{}))
    return;
  if (t - last_published_ < period_ - 1e-9) return;
  last_published_ = t;
  const BodyPose& p = odometry_->pose();
  Endpoints& e = *endpoints_;
  auto& m = e.odom_msg;
  m.header().stamp(from_ns(joint_stamp_));
  m.header().frame_id("odom");
  m.child_frame_id("base_link");
  m.pose().pose().position().x(p.position.x());
  m.pose().pose().position().y(p.position.y());
  m.pose().pose().position().z(p.position.z());
  m.pose().pose().orientation().x(p.orientation.x());
  m.pose().pose().orientation().y(p.orientation.y());
  m.pose().pose().orientation().z(p.orientation.z());
  m.pose().pose().orientation().w(p.orientation.w());
  // The filter's x, y and yaw block; z, roll and pitch (the IMUs' gravity: well known, not
  // estimated here) and the twist get fixed variances.
  const PoseFilter::Covariance& pc = odometry_->filter().covariance();
  auto& cov = m.pose().covariance();
  cov.fill(0.0);
  constexpr int kRows[3] = {0, 1, 5};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) cov[static_cast<std::size_t>(kRows[i] * 6 + kRows[j])] = pc(i, j);
  cov[2 * 6 + 2] = kZVariance;
  cov[3 * 6 + 3] = cov[4 * 6 + 4] = kTiltVariance;
  m.twist().twist().linear().x(p.linear_velocity.x());
  m.twist().twist().linear().y(p.linear_velocity.y());
  m.twist().twist().linear().z(p.linear_velocity.z());
  m.twist().twist().angular().x(p.angular_velocity.x());
  m.twist().twist().angular().y(p.angular_velocity.y());
  m.twist().twist().angular().z(p.angular_velocity.z());
  e.tf_msg.transforms().resize(1);
  auto& t_msg = e.tf_msg.transforms()[0];
  t_msg.header(m.header());
  t_msg.child_frame_id("base_link");
  t_msg.transform().translation().x(p.position.x());
  t_msg.transform().translation().y(p.position.y());
  t_msg.transform().translation().z(p.position.z());
  t_msg.transform().rotation(m.pose().pose().orientation());
  // Published under mutex_: nothing of this process answers odom or /tf synchronously.
  e.odom.publish(m);
  e.tf.publish(e.tf_msg);
}

}  // namespace snake_dc::controller
