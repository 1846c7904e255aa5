// The odometry on its topics: the chain from a latched robot_description, one update per stamp
// that both joint_states and imu carry, odom and /tf odom -> base_link at its period, and a
// robot_description that is no chain named with what is wrong.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <mutex>

#include "../helpers/test_support.hpp"
#include "geometry_msgs/msg/PoseWithCovarianceStampedPubSubTypes.h"
#include "nav_msgs/msg/OdometryPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/controller/odometry_publisher.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/ImuArrayPubSubTypes.h"
#include "std_msgs/msg/StringPubSubTypes.h"
#include "tf2_msgs/msg/TFMessagePubSubTypes.h"

using namespace snake_dc;
using namespace snake_dc::runtime;
using snake_dc::test::fresh;
using snake_dc::test::source;
using snake_dc::test::wait_until;

namespace {

std::string urdf() { return snake_dc::test::read_text(source("config/robots/sea_snake.urdf")); }

struct Rig {
  std::string ns = "/" + fresh("odom_test");
  DdsParticipant node_participant{fresh("odom_node")}, peer{fresh("odom_peer")};
  std::unique_ptr<controller::OdometryPublisher> odometry;
  Publisher<std_msgs::msg::StringPubSubType> description{peer, topic_to_dds(ns + "/robot_description"),
                                                         QosProfile::latched()};
  Publisher<sensor_msgs::msg::JointStatePubSubType> states{peer, topic_to_dds(ns + "/joint_states"),
                                                           QosProfile::reliable_default()};
  Publisher<snake_msgs::msg::ImuArrayPubSubType> imu{peer, topic_to_dds(ns + "/imu"), QosProfile::reliable_default()};
  std::unique_ptr<Subscription<nav_msgs::msg::OdometryPubSubType>> odom;
  std::unique_ptr<Subscription<tf2_msgs::msg::TFMessagePubSubType>> tf;
  std::mutex m;
  std::vector<nav_msgs::msg::Odometry> odoms;
  std::vector<geometry_msgs::msg::TransformStamped> transforms;

  explicit Rig(double period) {
    odometry = std::make_unique<controller::OdometryPublisher>(
        node_participant, [this](const std::string& name) { return ns + "/" + name; }, period);
    odom = std::make_unique<Subscription<nav_msgs::msg::OdometryPubSubType>>(
        peer, topic_to_dds(ns + "/odom"), QosProfile::sensor_data(), [this](const auto& o, const auto&) {
          std::lock_guard<std::mutex> lock(m);
          odoms.push_back(o);
        });
    // /tf is shared by every test and demo on the domain: only this rig's odom -> base_link.
    tf = std::make_unique<Subscription<tf2_msgs::msg::TFMessagePubSubType>>(
        peer, topic_to_dds("/tf"), QosProfile{true, false, 100}, [this](const auto& t, const auto&) {
          std::lock_guard<std::mutex> lock(m);
          for (const auto& x : t.transforms())
            if (x.header().frame_id() == "odom" && to_ns(x.header().stamp()) >= 1000000000LL) transforms.push_back(x);
        });
  }
  /// A straight body at rest, its head link turned `yaw` about z: joint states and IMUs stamped `t`.
  void send(double t, double yaw, bool with_imu = true, bool with_states = true) {
    const auto stamp = from_ns(static_cast<std::int64_t>(std::llround(t * 1e9)));
    if (with_states) {
      sensor_msgs::msg::JointState js;
      js.header().stamp(stamp);
      js.position(std::vector<double>(16, 0.0));
      js.effort(std::vector<double>(16, 0.0));
      states.publish(js);
    }
    if (with_imu) {
      snake_msgs::msg::ImuArray a;
      a.header().stamp(stamp);
      a.imus().resize(16);
      const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
      for (auto& i : a.imus()) {
        i.orientation().x(q.x());
        i.orientation().y(q.y());
        i.orientation().z(q.z());
        i.orientation().w(q.w());
      }
      imu.publish(a);
    }
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(m);
    return odoms.size();
  }
  /// Publishes the URDF and sends samples (from stamp `t`, a head yaw of 0.4 rad) until an
  /// estimate starts: until the readers have matched, samples may be lost.
  bool start(double& t) {
    std_msgs::msg::String d;
    d.data(urdf());
    description.publish(d);
    if (!wait_until([&] { return odometry->problem().empty(); }, std::chrono::seconds(20))) return false;
    return wait_until(
        [&] {
          send(t += 0.005, 0.4);
          return odometry->pose().has_value();
        },
        std::chrono::seconds(20));
  }
};

double yaw_of(const geometry_msgs::msg::Quaternion& q) {
  const Eigen::Matrix3d r = Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()).toRotationMatrix();
  return std::atan2(r(1, 0), r(0, 0));
}

}  // namespace

TEST(OdometryPublisher, OdomAndItsTransformComeFromStampsBothTopicsCarryAtItsPeriod) {
  Rig rig(0.02);
  double t = 1.0;
  ASSERT_TRUE(rig.start(t));
  const double first = rig.odometry->pose()->time;
  // Half the stamps have only their joint state, half only their IMUs: no update from either.
  for (int k = 0; k < 10; ++k) rig.send(t += 0.005, 0.4, k % 2 == 0, k % 2 == 1);
  const double before = t;
  for (int k = 0; k < 20; ++k) rig.send(t += 0.005, 0.4);  // 0.1 s of matched samples
  ASSERT_TRUE(wait_until([&] { return rig.odometry->pose()->time >= t - 1e-9; }, std::chrono::seconds(20)));
  const auto pose = *rig.odometry->pose();
  EXPECT_GE(pose.time, first);
  EXPECT_LT(pose.position.norm(), 1e-9);
  // base_link's x points toward the head: against the links' x, which points tailward.
  EXPECT_NEAR(std::remainder(pose.heading - (0.4 + M_PI), 2 * M_PI), 0.0, 1e-9);
  // odom is best effort: what went out before this test's readers matched is gone, so samples
  // keep coming while it waits (issue 46: waiting on samples already sent failed 3 times in 8).
  ASSERT_TRUE(wait_until(
      [&] {
        {
          std::lock_guard<std::mutex> lock(rig.m);
          if (!rig.odoms.empty() &&
              to_ns(rig.odoms.back().header().stamp()) > static_cast<std::int64_t>(before * 1e9) &&
              !rig.transforms.empty())
            return true;
        }
        rig.send(t += 0.005, 0.4);
        return false;
      },
      std::chrono::seconds(20)));
  std::lock_guard<std::mutex> lock(rig.m);
  const auto& o = rig.odoms.back();
  EXPECT_EQ(o.header().frame_id(), "odom");
  EXPECT_EQ(o.child_frame_id(), "base_link");
  EXPECT_NEAR(std::remainder(yaw_of(o.pose().pose().orientation()) - (0.4 + M_PI), 2 * M_PI), 0.0, 1e-9);
  // One message per 20 ms of stamps: consecutive ones at least that far apart.
  for (std::size_t k = 1; k < rig.odoms.size(); ++k)
    EXPECT_GE(to_ns(rig.odoms[k].header().stamp()) - to_ns(rig.odoms[k - 1].header().stamp()), 20000000 - 10);
  EXPECT_EQ(rig.transforms.back().child_frame_id(), "base_link");
  EXPECT_EQ(rig.transforms.back().transform().rotation().w(), o.pose().pose().orientation().w());
}

TEST(OdometryPublisher, ARobotDescriptionThatIsNoChainIsNamedAndGivesNoOdometry) {
  Rig rig(0.0);
  EXPECT_EQ(rig.odometry->problem(), "no robot_description received");
  std_msgs::msg::String d;
  d.data("<robot>\n<joint name=\"j\" type=\"fixed\"/></robot>");
  rig.description.publish(d);
  ASSERT_TRUE(
      wait_until([&] { return rig.odometry->problem() != "no robot_description received"; }, std::chrono::seconds(20)));
  EXPECT_EQ(rig.odometry->problem(), "robot_description:2: joint 'j': expected type revolute, got 'fixed'");
  for (int k = 1; k <= 20; ++k) rig.send(1.0 + 0.005 * k, 0.0);
  EXPECT_FALSE(rig.odometry->pose().has_value());
}

// external_pose: a pose of base_link in odom moves the estimate onto it; one in another frame or
// not finite is refused and counted, and changes nothing.
TEST(OdometryPublisher, AnExternalPoseInOdomMovesTheEstimateOthersAreRefused) {
  Rig rig(0.0);
  Publisher<geometry_msgs::msg::PoseWithCovarianceStampedPubSubType> external{
      rig.peer, topic_to_dds(rig.ns + "/external_pose"), QosProfile::reliable_default()};
  double t = 1.0;
  ASSERT_TRUE(rig.start(t));
  auto pose_msg = [](const std::string& frame, double x, double y, double yaw) {
    geometry_msgs::msg::PoseWithCovarianceStamped m;
    m.header().frame_id(frame);
    m.pose().pose().position().x(x);
    m.pose().pose().position().y(y);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    m.pose().pose().orientation().x(q.x());
    m.pose().pose().orientation().y(q.y());
    m.pose().pose().orientation().z(q.z());
    m.pose().pose().orientation().w(q.w());
    return m;
  };
  ASSERT_TRUE(wait_until(
      [&] {
        external.publish(pose_msg("odom", 1.5, -0.5, 0.25));
        return rig.odometry->external_poses() > 0;
      },
      std::chrono::seconds(20)));
  auto pose = *rig.odometry->pose();
  EXPECT_NEAR(pose.position.x(), 1.5, 1e-12);
  EXPECT_NEAR(pose.position.y(), -0.5, 1e-12);
  EXPECT_NEAR(std::remainder(pose.heading - 0.25, 2 * M_PI), 0.0, 1e-12);
  rig.send(t += 0.005, 0.4);  // the next sample (the body at rest) keeps the corrected pose
  ASSERT_TRUE(wait_until([&] { return rig.odometry->pose()->time >= t - 1e-9; }, std::chrono::seconds(20)));
  EXPECT_NEAR(rig.odometry->pose()->position.x(), 1.5, 1e-9);
  const std::uint64_t refused = rig.odometry->rejected_external_poses();
  external.publish(pose_msg("map", 9.0, 9.0, 0.0));
  external.publish(pose_msg("odom", NAN, 0.0, 0.0));
  ASSERT_TRUE(wait_until([&] { return rig.odometry->rejected_external_poses() == refused + 2; }));
  EXPECT_NEAR(rig.odometry->pose()->position.x(), 1.5, 1e-9);
}
