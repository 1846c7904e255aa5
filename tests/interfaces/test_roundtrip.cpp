// Every message type published and taken through Fast DDS, compared field by field.
#include <gtest/gtest.h>

#include <mutex>
#include <optional>

#include "../helpers/test_support.hpp"
#include "lifecycle_msgs/msg/TransitionEventPubSubTypes.h"
#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "lifecycle_msgs/srv/GetAvailableTransitionsPubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_msgs/msg/BodyStatePubSubTypes.h"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/GaitCommandPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"
#include "snake_msgs/msg/ModuleCommandArrayPubSubTypes.h"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"

using namespace snake_dc::runtime;
using snake_dc::test::unique;
using snake_dc::test::wait_until;

class Roundtrip : public ::testing::Test {
 protected:
  // Two participants: samples cross the transport, not an intra-process shortcut.
  DdsParticipant sender_{unique("rt_sender")};
  DdsParticipant receiver_{unique("rt_receiver")};

  template <class PST>
  typename PST::type roundtrip(const typename PST::type& sent, const std::string& name) {
    const std::string topic = topic_to_dds("/" + unique("roundtrip_" + name));
    std::mutex m;
    std::optional<typename PST::type> got;
    Subscription<PST> sub(receiver_, topic, QosProfile::reliable_default(),
                          [&](const typename PST::type& msg, const auto&) {
                            std::lock_guard<std::mutex> lock(m);
                            got = msg;
                          });
    Publisher<PST> pub(sender_, topic, QosProfile::reliable_default());
    EXPECT_TRUE(wait_until([&] { return pub.matched() > 0 && sub.matched() > 0; }));
    EXPECT_TRUE(pub.publish(sent));
    EXPECT_TRUE(wait_until([&] {
      std::lock_guard<std::mutex> lock(m);
      return got.has_value();
    })) << name;
    std::lock_guard<std::mutex> lock(m);
    return got.value_or(typename PST::type{});
  }
};

namespace {

std_msgs::msg::Header header(int sec, const std::string& frame) {
  std_msgs::msg::Header h;
  h.stamp().sec(sec);
  h.stamp().nanosec(123456789u);
  h.frame_id(frame);
  return h;
}

}  // namespace

TEST_F(Roundtrip, JointStateWithEmptyAndLongSequences) {
  sensor_msgs::msg::JointState empty;
  empty.header(header(-5, ""));
  auto got_empty = roundtrip<sensor_msgs::msg::JointStatePubSubType>(empty, "js_empty");
  EXPECT_EQ(got_empty.header().stamp().sec(), -5);
  EXPECT_TRUE(got_empty.name().empty());
  EXPECT_TRUE(got_empty.position().empty());

  sensor_msgs::msg::JointState js;
  js.header(header(1700000000, "snake_base"));
  for (int i = 0; i < 2000; ++i) {  // long: far beyond one UDP datagram after serialisation
    js.name().push_back("joint_" + std::to_string(i));
    js.position().push_back(0.001 * i);
    js.velocity().push_back(-0.5 * i);
    js.effort().push_back(1e-9 * i);
  }
  auto got = roundtrip<sensor_msgs::msg::JointStatePubSubType>(js, "js_long");
  EXPECT_EQ(got.header().stamp().sec(), 1700000000);
  EXPECT_EQ(got.header().stamp().nanosec(), 123456789u);
  EXPECT_EQ(got.header().frame_id(), "snake_base");
  ASSERT_EQ(got.name().size(), 2000u);
  EXPECT_EQ(got.name()[1999], "joint_1999");
  EXPECT_EQ(got.position()[1234], 0.001 * 1234);
  EXPECT_EQ(got.velocity()[7], -3.5);
  EXPECT_EQ(got.effort()[1999], 1e-9 * 1999);
  EXPECT_TRUE(got == js);
}

TEST_F(Roundtrip, ClockAndTransitionEvent) {
  rosgraph_msgs::msg::Clock c;
  c.clock().sec(42);
  c.clock().nanosec(999999999u);
  auto got = roundtrip<rosgraph_msgs::msg::ClockPubSubType>(c, "clock");
  EXPECT_EQ(got.clock().sec(), 42);
  EXPECT_EQ(got.clock().nanosec(), 999999999u);

  lifecycle_msgs::msg::TransitionEvent e;
  e.timestamp(18446744073709551615ull);
  e.transition().id(1);
  e.transition().label("configure");
  e.start_state().id(1);
  e.start_state().label("unconfigured");
  e.goal_state().id(10);
  e.goal_state().label("configuring");
  auto ge = roundtrip<lifecycle_msgs::msg::TransitionEventPubSubType>(e, "event");
  EXPECT_EQ(ge.timestamp(), 18446744073709551615ull);
  EXPECT_EQ(ge.transition().label(), "configure");
  EXPECT_EQ(ge.goal_state().id(), 10);
  EXPECT_TRUE(ge == e);
}

TEST_F(Roundtrip, LifecycleServiceTypes) {
  lifecycle_msgs::srv::ChangeState_Request r;
  r.transition().id(3);
  r.transition().label("activate");
  auto gr = roundtrip<lifecycle_msgs::srv::ChangeState_RequestPubSubType>(r, "cs_req");
  EXPECT_EQ(gr.transition().id(), 3);
  lifecycle_msgs::srv::GetAvailableTransitions_Response t;
  for (int i = 0; i < 3; ++i) {
    lifecycle_msgs::msg::TransitionDescription d;
    d.transition().id(static_cast<uint8_t>(i));
    d.start_state().label("s" + std::to_string(i));
    t.available_transitions().push_back(d);
  }
  auto gt = roundtrip<lifecycle_msgs::srv::GetAvailableTransitions_ResponsePubSubType>(t, "gat");
  ASSERT_EQ(gt.available_transitions().size(), 3u);
  EXPECT_EQ(gt.available_transitions()[2].start_state().label(), "s2");
}

TEST_F(Roundtrip, SnakeCommandsAndState) {
  snake_msgs::msg::GaitCommand g;
  g.header(header(3, "base"));
  g.strategy("ds");
  g.planar(true);
  g.lateral().amplitude(0.628);
  g.lateral().spatial_frequency(6.283);
  g.lateral().temporal_frequency(-1.5);
  g.dorsal().offset(0.1);
  g.dorsal().phase(1.57);
  auto gg = roundtrip<snake_msgs::msg::GaitCommandPubSubType>(g, "gait");
  EXPECT_EQ(gg.strategy(), "ds");
  EXPECT_TRUE(gg.planar());
  EXPECT_EQ(gg.lateral().temporal_frequency(), -1.5);
  EXPECT_EQ(gg.dorsal().phase(), 1.57);
  EXPECT_TRUE(gg == g);

  snake_msgs::msg::JointCommand jc;
  jc.position({0.1, -0.2, 0.3});
  jc.name({"a", "b", "c"});
  auto gj = roundtrip<snake_msgs::msg::JointCommandPubSubType>(jc, "jc");
  EXPECT_EQ(gj.position()[1], -0.2);
  EXPECT_TRUE(gj.velocity().empty());
  EXPECT_TRUE(gj == jc);

  snake_msgs::msg::ControllerState cs;
  cs.strategy("pdc");
  cs.gait_time(12.5);
  cs.holding(true);
  cs.rejected_joint_states(7);
  for (int j = 0; j < 4; ++j) {
    snake_msgs::msg::WindowState w;
    w.id(static_cast<uint32_t>(j));
    w.s_left(-0.2 + 0.5 * j);
    w.s_right(0.3 + 0.5 * j);
    w.amplitude(0.6 + 0.01 * j);
    w.amplitude_rate(-0.1);
    w.absition(-1.3);
    w.mode(snake_msgs::msg::WindowState_Constants::MODE_PDC);
    cs.lateral().windows().push_back(w);
  }
  cs.lateral().friction_offset(0.05);
  cs.position_setpoints(std::vector<double>(16, 0.25));
  auto gc = roundtrip<snake_msgs::msg::ControllerStatePubSubType>(cs, "cs");
  ASSERT_EQ(gc.lateral().windows().size(), 4u);
  EXPECT_EQ(gc.lateral().windows()[3].s_left(), -0.2 + 1.5);
  EXPECT_EQ(gc.lateral().windows()[2].mode(), 1);
  EXPECT_TRUE(gc.dorsal().windows().empty());
  EXPECT_TRUE(gc == cs);
}

TEST_F(Roundtrip, ModuleBusAndGroundTruth) {
  snake_msgs::msg::ModuleFeedbackArray fb;
  fb.sequence_number(1ull << 40);
  for (uint16_t i = 0; i < 16; ++i) {
    snake_msgs::msg::ModuleFeedback m;
    m.id(static_cast<uint16_t>(100 + i));
    m.output_angle(0.1 * i);
    m.spring_deflection(-0.01 * i);
    m.motor_angle(0.09 * i);
    m.velocity(2.0);
    m.temperature(41.5);
    m.fault_flags(snake_msgs::msg::ModuleFeedback_Constants::FAULT_TORQUE_LIMIT);
    m.rejected_commands(i);
    fb.modules().push_back(m);
  }
  auto gf = roundtrip<snake_msgs::msg::ModuleFeedbackArrayPubSubType>(fb, "fb");
  ASSERT_EQ(gf.modules().size(), 16u);
  EXPECT_EQ(gf.modules()[15].id(), 115);
  EXPECT_EQ(gf.modules()[3].fault_flags(), 4u);
  EXPECT_TRUE(gf == fb);

  snake_msgs::msg::ModuleCommandArray mc;
  mc.feedback_sequence_number(99);
  snake_msgs::msg::ModuleCommand c;
  c.id(7);
  c.mode(snake_msgs::msg::ModuleCommand_Constants::MODE_LIMP);
  c.position(0.5);
  c.torque_limit(7.0);
  mc.modules().push_back(c);
  auto gm = roundtrip<snake_msgs::msg::ModuleCommandArrayPubSubType>(mc, "mc");
  EXPECT_EQ(gm.modules()[0].mode(), 2);
  EXPECT_TRUE(gm == mc);

  snake_msgs::msg::BodyState b;
  for (int i = 0; i < 16; ++i) {
    geometry_msgs::msg::Pose p;
    p.position().x(0.064 * i);
    p.orientation().w(1.0);
    b.link_poses().push_back(p);
  }
  b.geometric_center().x(0.48);
  b.center_velocity().y(-0.01);
  b.contact_count(12);
  auto gb = roundtrip<snake_msgs::msg::BodyStatePubSubType>(b, "body");
  EXPECT_EQ(gb.link_poses()[15].position().x(), 0.064 * 15);
  EXPECT_EQ(gb.link_poses()[0].orientation().w(), 1.0);
  EXPECT_EQ(gb.contact_count(), 12u);
  EXPECT_TRUE(gb == b);
}

TEST(CrossProcess, JointStateEchoedByAnotherProcess) {
  const std::string in = "/" + unique("echo_in");
  const std::string out = "/" + unique("echo_out");
  snake_dc::test::ChildProcess peer({snake_dc::test::built("dds_echo_peer"), topic_to_dds(in), topic_to_dds(out)});
  ASSERT_TRUE(peer.started());
  DdsParticipant participant(unique("echo_client"));
  std::mutex m;
  std::optional<sensor_msgs::msg::JointState> got;
  Subscription<sensor_msgs::msg::JointStatePubSubType> sub(participant, topic_to_dds(out),
                                                           QosProfile::reliable_default(),
                                                           [&](const sensor_msgs::msg::JointState& js, const auto&) {
                                                             std::lock_guard<std::mutex> lock(m);
                                                             got = js;
                                                           });
  Publisher<sensor_msgs::msg::JointStatePubSubType> pub(participant, topic_to_dds(in), QosProfile::reliable_default());
  ASSERT_TRUE(wait_until([&] { return pub.matched() > 0 && sub.matched() > 0; }, std::chrono::milliseconds(10000)))
      << peer.output();
  sensor_msgs::msg::JointState js;
  js.name({"j0", "j1"});
  js.position({0.5, -0.25});
  js.effort({1.5, 2.5});
  // Re-sent until echoed: our writer can match the peer's reader before the peer matched us, and
  // a volatile reader drops what was written before its match.
  ASSERT_TRUE(wait_until([&] {
    pub.publish(js);
    std::lock_guard<std::mutex> lock(m);
    return got.has_value();
  })) << peer.output();
  EXPECT_TRUE(*got == js);
}
