// The controller's Traverse action in the component: goals refused while inactive or malformed
// (and counted), a goal that drives the teleop (cmd_vel refused meanwhile), preempted by a newer
// one, cancelled at the next step, and stopped by deactivation: each with its status and outcome.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <mutex>

#include "../helpers/test_support.hpp"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/runtime/action_client.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/ImuArrayPubSubTypes.h"
#include "std_msgs/msg/StringPubSubTypes.h"

using namespace snake_dc;
using namespace snake_dc::runtime;
using snake_dc::interfaces::TraverseAction;
using snake_dc::test::fresh;
using snake_dc::test::wait_until;
using std::chrono::milliseconds;
namespace Outcomes = snake_msgs::action::Traverse_Result_Constants;

namespace {

constexpr milliseconds kWait{10000};

struct Rig {
  std::string ns = "/" + fresh("traverse_test");
  std::unique_ptr<controller::ControllerComponent> node;
  DdsParticipant peer{fresh("traverse_peer")};
  Publisher<std_msgs::msg::StringPubSubType> description{peer, topic_to_dds(ns + "/robot_description"),
                                                         QosProfile::latched()};
  Publisher<sensor_msgs::msg::JointStatePubSubType> states{peer, topic_to_dds(ns + "/joint_states"),
                                                           QosProfile::reliable_default()};
  Publisher<snake_msgs::msg::ImuArrayPubSubType> imu{peer, topic_to_dds(ns + "/imu"), QosProfile::reliable_default()};
  std::unique_ptr<Subscription<snake_msgs::msg::ControllerStatePubSubType>> state;
  std::mutex m;
  std::string teleop_motion;
  double stamp = 1.0;

  Rig() {
    node = std::make_unique<controller::ControllerComponent>(LifecycleNode::Options{
        "controller", ns, {}, {"friction_calibration:=none", "gait:=paper_undulation", "odometry_period:=0.0"}});
    state = std::make_unique<Subscription<snake_msgs::msg::ControllerStatePubSubType>>(
        peer, topic_to_dds(ns + "/controller_state"), QosProfile::sensor_data(), [this](const auto& s, const auto&) {
          std::lock_guard<std::mutex> lock(m);
          teleop_motion = s.teleop_motion();
        });
    std_msgs::msg::String d;
    d.data(snake_dc::test::read_text(snake_dc::test::source("config/robots/sea_snake.urdf")));
    description.publish(d);
  }
  /// One straight body at rest: a joint state and the IMUs with the same stamp, 5 ms on.
  void send() {
    stamp += 0.005;
    const auto t = from_ns(static_cast<std::int64_t>(std::llround(stamp * 1e9)));
    sensor_msgs::msg::JointState js;
    js.header().stamp(t);
    js.position(std::vector<double>(16, 0.0));
    js.effort(std::vector<double>(16, 0.0));
    states.publish(js);
    snake_msgs::msg::ImuArray a;
    a.header().stamp(t);
    a.imus().resize(16);
    for (auto& i : a.imus()) i.orientation().w(1.0);
    imu.publish(a);
  }
  /// Steps until `done` holds.
  bool step_until(const std::function<bool()>& done) {
    return wait_until([&] {
      send();
      return done();
    });
  }
};

TraverseAction::Goal goal(double x, double tolerance = 0.1) {
  TraverseAction::Goal g;
  g.target().x(x);
  g.relative(true);
  g.tolerance(tolerance);
  return g;
}

}  // namespace

TEST(TraverseServer, RefusesPreemptsCancelsAndStopsGoalsByTheRules) {
  Rig rig;
  ActionClient<TraverseAction> client(rig.peer, rig.ns + "/traverse");
  ASSERT_EQ(rig.node->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(client.wait_for_server(kWait));
  auto sent = client.send_goal(goal(1.0), kWait);
  ASSERT_TRUE(sent);
  EXPECT_FALSE(sent->accepted) << "inactive";
  ASSERT_EQ(rig.node->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(wait_until([&] { return rig.states.matched() > 0 && rig.imu.matched() > 0; }));

  // Active with its odometry running: a malformed goal is still refused.
  ASSERT_TRUE(rig.step_until([&] {
    const auto r = client.send_goal(goal(1.0), milliseconds(2000));
    if (r && r->accepted) client.cancel(r->id, kWait);  // (odometry ready: cancelled below as any goal)
    return r && r->accepted;
  }));
  rig.step_until([&] { return true; });
  sent = client.send_goal(goal(1.0, 0.0), kWait);
  ASSERT_TRUE(sent);
  EXPECT_FALSE(sent->accepted) << "tolerance 0";

  // A goal drives the teleop; cmd_vel is refused meanwhile.
  const auto a = client.send_goal(goal(5.0), kWait);
  ASSERT_TRUE(a && a->accepted);
  ASSERT_TRUE(rig.step_until([&] {
    std::lock_guard<std::mutex> lock(rig.m);
    return rig.teleop_motion == "forward";
  }));
  Publisher<geometry_msgs::msg::TwistPubSubType> cmd_vel(rig.peer, topic_to_dds(rig.ns + "/cmd_vel"),
                                                         QosProfile::reliable_default());
  geometry_msgs::msg::Twist twist;
  twist.linear().x(0.01);
  ASSERT_TRUE(wait_until([&] {
    cmd_vel.publish(twist);
    return rig.node->rejected_cmd_vel() > 0;
  }));

  // A newer goal preempts it.
  const auto b = client.send_goal(goal(5.0), kWait);
  ASSERT_TRUE(b && b->accepted);
  auto ra = client.get_result(a->id, kWait);
  ASSERT_TRUE(ra);
  EXPECT_EQ(ra->status, GoalStatus::kAborted);
  EXPECT_EQ(ra->result.outcome(), Outcomes::OUTCOME_PREEMPTED);
  EXPECT_EQ(ra->result.message(), "preempted by goal " + to_string(b->id));

  // Cancelled: taken now, finished at the next control step.
  const auto c = client.cancel(b->id, kWait);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->return_code(), 0);
  ASSERT_EQ(c->goals_canceling().size(), 1u);
  rig.send();
  auto rb = client.get_result(b->id, kWait);
  ASSERT_TRUE(rb);
  EXPECT_EQ(rb->status, GoalStatus::kCanceled);
  EXPECT_EQ(rb->result.outcome(), Outcomes::OUTCOME_CANCELED);

  // Deactivation stops a running goal.
  const auto d = client.send_goal(goal(5.0), kWait);
  ASSERT_TRUE(d && d->accepted);
  int steps = 0;
  ASSERT_TRUE(rig.step_until([&] { return ++steps >= 20; }));  // some stamp time of the goal
  ASSERT_EQ(rig.node->trigger(Transition::kDeactivate).callback_return, CallbackReturn::kSuccess);
  auto rd = client.get_result(d->id, kWait);
  ASSERT_TRUE(rd);
  EXPECT_EQ(rd->status, GoalStatus::kAborted);
  EXPECT_EQ(rd->result.outcome(), Outcomes::OUTCOME_STOPPED);
  EXPECT_EQ(rd->result.message(), "the controller was deactivated");
  EXPECT_GT(rd->result.elapsed(), 0.0);
  sent = client.send_goal(goal(1.0), kWait);
  ASSERT_TRUE(sent);
  EXPECT_FALSE(sent->accepted) << "inactive again";
}

namespace {
/// The id TraverseServer::submit gives its n-th goal: "goal_pose", then n.
GoalId goal_pose_id(std::uint64_t n) {
  GoalId id{};
  const char tag[] = "goal_pose";
  std::copy(tag, tag + sizeof tag - 1, id.begin());
  for (int k = 0; k < 7; ++k) id[static_cast<std::size_t>(9 + k)] = static_cast<std::uint8_t>(n >> (8 * k));
  return id;
}
}  // namespace

// goal_pose (RViz's "2D Goal Pose", nav2's topic): a pose in odom starts a Traverse goal that
// drives the teleop, a second one preempts it (as a newer action goal does), one in another
// frame or not finite is refused and counted; the goals are on the action's protocol.
TEST(TraverseServer, AGoalPoseStartsAGoalAndANewerOnePreemptsIt) {
  Rig rig;
  ActionClient<TraverseAction> client(rig.peer, rig.ns + "/traverse");
  Publisher<geometry_msgs::msg::PoseStampedPubSubType> goal_pose(rig.peer, topic_to_dds(rig.ns + "/goal_pose"),
                                                                 QosProfile::reliable_default());
  ASSERT_EQ(rig.node->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  ASSERT_EQ(rig.node->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(client.wait_for_server(kWait));
  ASSERT_TRUE(wait_until([&] { return rig.states.matched() > 0 && rig.imu.matched() > 0 && goal_pose.matched() > 0; }));
  auto pose = [](const std::string& frame, double x, double y) {
    geometry_msgs::msg::PoseStamped m;
    m.header().frame_id(frame);
    m.pose().position().x(x);
    m.pose().position().y(y);
    m.pose().orientation().w(1.0);
    return m;
  };
  goal_pose.publish(pose("map", 1.0, 0.0));
  goal_pose.publish(pose("odom", std::nan(""), 0.0));
  ASSERT_TRUE(rig.step_until([&] { return rig.node->rejected_goal_poses() >= 2u; }));
  // The odometry runs once a sample is in; the first goal_pose taken then drives the teleop.
  ASSERT_TRUE(rig.step_until([&] {
    goal_pose.publish(pose("odom", 5.0, 0.0));
    std::lock_guard<std::mutex> lock(rig.m);
    return rig.teleop_motion == "forward";
  }));
  const std::uint32_t refused_before = rig.node->rejected_goal_poses();  // those before the odometry ran
  // Of the goals taken so far (one per publication while the odometry started), the last runs:
  // the earlier ones answer get_result at once (preempted), the running one only when it ends.
  std::uint64_t n = 1;
  for (;; ++n) {
    const auto r = client.get_result(goal_pose_id(n), milliseconds(300));
    if (!r) break;  // still running
    ASSERT_EQ(r->status, GoalStatus::kAborted) << "goal " << n;
  }
  goal_pose.publish(pose("odom", -5.0, 1.0));
  const auto preempted = client.get_result(goal_pose_id(n), kWait);
  ASSERT_TRUE(preempted);
  EXPECT_EQ(preempted->status, GoalStatus::kAborted);
  EXPECT_EQ(preempted->result.outcome(), Outcomes::OUTCOME_PREEMPTED);
  EXPECT_EQ(preempted->result.message(), "preempted by goal " + to_string(goal_pose_id(n + 1)));
  EXPECT_EQ(rig.node->rejected_goal_poses(), refused_before);
  // An action client cancels a goal_pose goal as any other.
  const auto c = client.cancel(goal_pose_id(n + 1), kWait);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->return_code(), 0);
  rig.send();
  const auto canceled = client.get_result(goal_pose_id(n + 1), kWait);
  ASSERT_TRUE(canceled);
  EXPECT_EQ(canceled->status, GoalStatus::kCanceled);
}
