// The controller component over DDS: parameters, stepping on joint states, malformed and stale
// states, deactivation.
#include <gtest/gtest.h>

#include <set>

#include <filesystem>
#include <mutex>

#include "../helpers/test_support.hpp"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "sensor_msgs/msg/JoyPubSubTypes.h"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/GaitCommandPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"

using namespace snake_dc;
using namespace snake_dc::runtime;
using snake_dc::test::fresh;
using snake_dc::test::wait_until;

namespace {

struct Rig {
  std::string ns = "/" + fresh("ctl_test");
  std::unique_ptr<controller::ControllerComponent> node;
  DdsParticipant peer{fresh("ctl_peer")};
  std::unique_ptr<Publisher<sensor_msgs::msg::JointStatePubSubType>> states;
  std::unique_ptr<Subscription<snake_msgs::msg::JointCommandPubSubType>> commands;
  std::unique_ptr<Subscription<snake_msgs::msg::ControllerStatePubSubType>> state;
  std::mutex m;
  std::vector<snake_msgs::msg::JointCommand> got;
  bool saw_holding = false;
  std::size_t windows_seen = 0;
  std::string last_strategy;
  std::set<std::string> strategies_seen;
  double last_nominal = 0.0;
  std::string teleop_motion, gait;
  std::uint32_t rejected_cmd_vel = 0;
  double lateral_offset_setpoint_mean = 0.0;

  explicit Rig(std::vector<std::string> overrides = {"friction_calibration:=none"}) {
    node = std::make_unique<controller::ControllerComponent>(LifecycleNode::Options{"controller", ns, {}, overrides});
    states = std::make_unique<Publisher<sensor_msgs::msg::JointStatePubSubType>>(
        peer, topic_to_dds(ns + "/joint_states"), QosProfile::reliable_default());
    commands = std::make_unique<Subscription<snake_msgs::msg::JointCommandPubSubType>>(
        peer, topic_to_dds(ns + "/joint_commands"), QosProfile::sensor_data(), [this](const auto& c, const auto&) {
          std::lock_guard<std::mutex> lock(m);
          got.push_back(c);
        });
    state = std::make_unique<Subscription<snake_msgs::msg::ControllerStatePubSubType>>(
        peer, topic_to_dds(ns + "/controller_state"), QosProfile::sensor_data(), [this](const auto& s, const auto&) {
          std::lock_guard<std::mutex> lock(m);
          saw_holding |= s.holding();
          windows_seen = std::max(windows_seen, s.lateral().windows().size());
          last_strategy = s.strategy();
          strategies_seen.insert(s.strategy());
          if (!s.lateral().windows().empty()) last_nominal = s.lateral().windows()[0].nominal_amplitude();
          teleop_motion = s.teleop_motion();
          gait = s.gait();
          rejected_cmd_vel = s.rejected_cmd_vel();
        });
  }
  /// Whether a command answered the joint state stamped `t`.
  bool answered(double t) {
    std::lock_guard<std::mutex> lock(m);
    for (const auto& c : got)
      if (to_ns(c.header().stamp()) == static_cast<std::int64_t>(t * 1e9)) return true;
    return false;
  }
  void send(double t, std::vector<double> q, std::vector<double> effort) {
    sensor_msgs::msg::JointState js;
    js.header().stamp(from_ns(static_cast<std::int64_t>(t * 1e9)));
    js.position(q);
    js.effort(effort);
    states->publish(js);
  }
  std::size_t count() {
    std::lock_guard<std::mutex> lock(m);
    return got.size();
  }
  /// Steps the controller with zero joint states 5 ms apart (after `before` each time, e.g. a
  /// command to resend) until `done` holds under the state lock; `stamp` is the last one sent, s.
  double stamp = 0.0;
  bool step_until(const std::function<bool()>& done, const std::function<void()>& before = {}) {
    const std::vector<double> zeros(16, 0.0);
    return wait_until([&] {
      if (before) before();
      send(stamp += 0.005, zeros, zeros);
      std::lock_guard<std::mutex> lock(m);
      return done();
    });
  }
};

}  // namespace

TEST(ControllerComponent, InvalidParameterKeepsItUnconfiguredWithTheCoreMessage) {
  Rig rig({"lateral.stiffness:=-1"});
  const auto r = rig.node->trigger(Transition::kConfigure);
  EXPECT_EQ(r.callback_return, CallbackReturn::kFailure);
  EXPECT_EQ(rig.node->state(), State::kUnconfigured);
  EXPECT_EQ(rig.node->last_error(), "parameter 'lateral.stiffness': expected a finite number > 0, got -1");
}

TEST(ControllerComponent, StepsOnJointStatesRejectsMalformedOnesAndReportsStaleness) {
  Rig rig;
  ASSERT_EQ(rig.node->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(wait_until([&] { return rig.states->matched() > 0 && rig.commands->matched() > 0; }));
  const std::vector<double> zeros(16, 0.0);
  // Inactive: seen, ignored, no command. Sent until one arrives: right after matching, the
  // controller's reader may not have discovered this writer yet (a fresh root lost the first).
  // Same-process delivery is synchronous, so none is still in flight once the count moved.
  ASSERT_TRUE(wait_until([&] {
    if (rig.node->ignored_joint_states() >= 1u) return true;
    rig.send(9.0, zeros, zeros);
    return false;
  }));
  ASSERT_EQ(rig.node->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  for (int k = 0; k < 20; ++k) rig.send(0.005 * k, zeros, zeros);
  ASSERT_TRUE(wait_until([&] { return rig.count() >= 20; }));
  EXPECT_FALSE(rig.answered(9.0));
  {
    std::lock_guard<std::mutex> lock(rig.m);
    EXPECT_EQ(to_ns(rig.got.back().header().stamp()),
              static_cast<std::int64_t>(0.005 * 19 * 1e9));  // answers its state
    ASSERT_EQ(rig.got.back().position().size(), 16u);
    EXPECT_NE(rig.got.back().position()[0], 0.0);  // the serpenoid, not zeros
  }
  // Malformed: wrong length, NaN, infinite effort: dropped, counted, no command.
  const std::size_t before = rig.count();
  rig.send(0.2, std::vector<double>(15, 0.0), std::vector<double>(15, 0.0));
  auto nan = zeros;
  nan[3] = std::nan("");
  rig.send(0.205, nan, zeros);
  auto inf = zeros;
  inf[0] = INFINITY;
  rig.send(0.21, zeros, inf);
  ASSERT_TRUE(wait_until([&] { return rig.node->rejected_joint_states() == 3u; }));
  EXPECT_EQ(rig.count(), before);  // counted in the callback that returned without publishing
  // No states: holding is reported after state_timeout (0.1 s); states back: resumes.
  ASSERT_TRUE(wait_until([&] { return rig.node->holding(); }, std::chrono::milliseconds(2000)));
  ASSERT_TRUE(wait_until([&] {
    std::lock_guard<std::mutex> lock(rig.m);
    return rig.saw_holding;
  }));
  rig.send(0.3, zeros, zeros);
  ASSERT_TRUE(wait_until([&] { return !rig.node->holding() && rig.count() > before; }));
  EXPECT_GE(rig.windows_seen, 3u);
  // Deactivated: states are no longer answered.
  ASSERT_EQ(rig.node->trigger(Transition::kDeactivate).callback_return, CallbackReturn::kSuccess);
  const auto ignored = rig.node->ignored_joint_states();
  ASSERT_TRUE(wait_until([&] {
    if (rig.node->ignored_joint_states() > ignored) return true;
    rig.send(0.305, zeros, zeros);
    return false;
  }));
  EXPECT_FALSE(rig.answered(0.305));
}

TEST(ControllerComponent, GaitCommandsChangeStrategyAndAmplitudeWhileActiveAndBadOnesAreRefused) {
  Rig rig;
  ASSERT_EQ(rig.node->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  ASSERT_EQ(rig.node->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  Publisher<snake_msgs::msg::GaitCommandPubSubType> gait(rig.peer, topic_to_dds(rig.ns + "/gait"),
                                                         QosProfile::latched());
  ASSERT_TRUE(wait_until([&] { return gait.matched() > 0 && rig.states->matched() > 0; }));
  auto step_until = [&](const std::function<bool()>& done) { return rig.step_until(done); };
  ASSERT_TRUE(step_until([&] { return rig.last_strategy == "ds"; }));
  snake_msgs::msg::GaitCommand g;
  g.strategy("nc");
  g.planar(true);
  g.lateral().amplitude(0.4);
  g.lateral().spatial_frequency(2.0 * M_PI);
  g.lateral().temporal_frequency(2.0);
  gait.publish(g);
  ASSERT_TRUE(step_until([&] { return rig.last_strategy == "nc" && std::abs(rig.last_nominal - 0.4) < 1e-12; }));
  g.strategy("pdc");
  g.lateral().spatial_frequency(-1.0);  // invalid: the whole command is refused
  gait.publish(g);
  // A valid command after it on the same reliable writer: once it applies, the invalid one was seen.
  g.strategy("nc");
  g.lateral().spatial_frequency(2.0 * M_PI);
  g.lateral().amplitude(0.45);
  gait.publish(g);
  ASSERT_TRUE(step_until([&] { return std::abs(rig.last_nominal - 0.45) < 1e-12; }));
  std::lock_guard<std::mutex> lock(rig.m);
  EXPECT_EQ(rig.last_strategy, "nc");
  EXPECT_EQ(rig.strategies_seen.count("pdc"), 0u);  // never applied, not even for one step
}

TEST(ControllerComponent, CalibrationFileRoundTripsPerRegionOffsetsAndRefusesTheWrongCount) {
  controller::ControllerParams params;
  params.absition_frame = controller::AbsitionFrame::kRegion;
  controller::DirectionalComplianceController core(params);
  core.set_friction_offset(controller::Plane::kLateral, -0.03);
  core.set_region_friction_offset(controller::Plane::kLateral, 1, -0.0625);
  const std::string file = (std::filesystem::temp_directory_path() / (fresh("offsets") + ".yaml")).string();
  controller::write_friction_offsets(file, core, "a test");
  const auto declarations = controller::declare_controller_parameters();
  const auto setup = controller::controller_setup_from(
      Parameters::load(declarations, {}, "/snake/controller",
                       {"friction_calibration:=file", "calibration_file:=" + file, "absition_frame:=region"}));
  EXPECT_EQ(setup.lateral_offset, -0.03);
  ASSERT_EQ(setup.lateral_region_offsets.size(), 3u);
  EXPECT_EQ(setup.lateral_region_offsets[0], -0.03);
  EXPECT_EQ(setup.lateral_region_offsets[1], -0.0625);
  const auto rebuilt = controller::make_controller_core(setup);
  EXPECT_EQ(rebuilt->region(controller::Plane::kLateral, 1).friction_offset, -0.0625);
  EXPECT_EQ(rebuilt->region(controller::Plane::kLateral, 2).friction_offset, -0.03);
  try {
    controller::controller_setup_from(
        Parameters::load(declarations, {}, "/snake/controller",
                         {"friction_calibration:=file", "calibration_file:=" + file, "region_count:=2"}));
    FAIL() << "accepted 3 region offsets for 2 regions";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("key 'lateral_regions': expected 2 offsets (region_count), got 3"),
              std::string::npos)
        << e.what();
  }
}

TEST(ControllerComponent, CmdVelDrivesTheGaitRefusesBadTwistsAndTheDeadmanStops) {
  Rig rig({"friction_calibration:=none", "gait:=paper_undulation"});
  ASSERT_EQ(rig.node->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  ASSERT_EQ(rig.node->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  Publisher<geometry_msgs::msg::TwistPubSubType> cmd_vel(rig.peer, topic_to_dds(rig.ns + "/cmd_vel"),
                                                         QosProfile::reliable_default());
  ASSERT_TRUE(wait_until([&] { return cmd_vel.matched() > 0 && rig.states->matched() > 0; }));
  auto twist = [](double x, double z) {
    geometry_msgs::msg::Twist m;
    m.linear().x(x);
    m.angular().z(z);
    return m;
  };
  auto step_until = [&](const std::function<bool()>& done, const geometry_msgs::msg::Twist* send = nullptr) {
    return rig.step_until(done, [&] {
      if (send) cmd_vel.publish(*send);
    });
  };
  ASSERT_TRUE(step_until([&] { return rig.gait == "paper_undulation" && rig.teleop_motion.empty(); }));
  const auto ahead = twist(0.025, 0.0);
  ASSERT_TRUE(step_until([&] { return rig.teleop_motion == "forward"; }, &ahead));
  // Refused and counted, never applied: NaN, turning in place on a planar robot. Beyond
  // max_linear: clamped, taken and counted.
  const auto bad = twist(std::nan(""), 0.0), fast = twist(1.0, 0.0), spin = twist(0.0, 0.2);
  cmd_vel.publish(bad);
  cmd_vel.publish(fast);
  cmd_vel.publish(spin);
  ASSERT_TRUE(step_until([&] { return rig.rejected_cmd_vel >= 2u && rig.node->clamped_cmd_vel() >= 1u; }));
  EXPECT_EQ(rig.node->rejected_cmd_vel(), 2u);
  EXPECT_EQ(rig.node->clamped_cmd_vel(), 1u);
  // No more cmd_vel: after cmd_vel_timeout (0.5 s of gait time) and the 1 s ramp the motion stops.
  const double silent_from = rig.stamp;
  ASSERT_TRUE(step_until([&] { return rig.teleop_motion == "stopped"; }));
  EXPECT_GE(rig.stamp - silent_from, 0.5);
  EXPECT_LT(rig.stamp - silent_from, 0.5 + 1.0 + 0.1);
}

TEST(ControllerComponent, AnUnknownOrUnrunnableGaitIsRefusedWithTheKnownOnes) {
  Rig unknown({"friction_calibration:=none", "gait:=moonwalk"});
  EXPECT_EQ(unknown.node->trigger(Transition::kConfigure).callback_return, CallbackReturn::kFailure);
  EXPECT_EQ(
      unknown.node->last_error(),
      "parameter 'gait': unknown gait 'moonwalk' (known: paper_undulation, lateral_undulation, linear_progression, "
      "sidewinding, rolling, rolling_helix, differential_turning, reversal_turning, slithering)");
  Rig planar({"friction_calibration:=none", "gait:=sidewinding"});
  EXPECT_EQ(planar.node->trigger(Transition::kConfigure).callback_return, CallbackReturn::kFailure);
  EXPECT_EQ(planar.node->last_error(),
            "parameter 'gait': gait 'sidewinding' bends the dorsal plane: it needs planar: false");
}

TEST(ControllerComponent, AJoystickDrivesWhileTheEnableButtonIsHeld) {
  Rig rig({"friction_calibration:=none", "gait:=paper_undulation"});
  ASSERT_EQ(rig.node->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  ASSERT_EQ(rig.node->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  Publisher<sensor_msgs::msg::JoyPubSubType> joy(rig.peer, topic_to_dds(rig.ns + "/joy"), QosProfile::sensor_data());
  ASSERT_TRUE(wait_until([&] { return joy.matched() > 0 && rig.states->matched() > 0; }));
  sensor_msgs::msg::Joy released;
  released.axes({0.0f, 1.0f, 0.0f, 0.0f});  // left stick up
  released.buttons({0, 0, 0, 0, 0, 0});
  sensor_msgs::msg::Joy held = released;
  held.buttons()[4] = 1;  // l_bumper
  // Released: a stick pushed moves nothing (teleop never starts).
  const std::vector<double> zeros(16, 0.0);
  for (int k = 0; k < 50; ++k) {
    joy.publish(released);
    rig.send(rig.stamp += 0.005, zeros, zeros);
  }
  ASSERT_TRUE(rig.step_until([&] { return rig.gait == "paper_undulation"; }));
  {
    std::lock_guard<std::mutex> lock(rig.m);
    EXPECT_EQ(rig.teleop_motion, "");
  }
  ASSERT_TRUE(rig.step_until([&] { return rig.teleop_motion == "forward"; }, [&] { joy.publish(held); }));
}

TEST(ControllerComponent, AGaitByNameLiveAndItsNameOnlyWhileItRunsUnchanged) {
  Rig rig({"friction_calibration:=none", "gait:=paper_undulation"});
  ASSERT_EQ(rig.node->trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  ASSERT_EQ(rig.node->trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(wait_until([&] { return rig.states->matched() > 0; }));
  auto step_until = [&](const std::function<bool()>& done) { return rig.step_until(done); };
  auto set = [&](const std::string& name, auto value) {
    rcl_interfaces::msg::Parameter p;
    p.name(name);
    if constexpr (std::is_same_v<decltype(value), double>) {
      p.value().type(3);
      p.value().double_value(value);
    } else {
      p.value().type(4);
      p.value().string_value(value);
    }
    return rig.node->set_parameters({p});
  };
  ASSERT_TRUE(step_until([&] { return rig.gait == "paper_undulation"; }));
  EXPECT_EQ(set("gait", std::string("lateral_undulation")).reason, "");
  ASSERT_TRUE(step_until([&] { return rig.gait == "lateral_undulation" && std::abs(rig.last_nominal - 0.6) < 1e-12; }));
  const auto refused = set("gait", std::string("sidewinding"));  // planar: refused, nothing changes
  EXPECT_FALSE(refused.successful);
  EXPECT_EQ(refused.reason, "gait 'sidewinding' bends the dorsal plane: it needs planar: false");
  EXPECT_EQ(set("lateral.amplitude", 0.5).reason, "");  // now another gait than the library's
  ASSERT_TRUE(step_until([&] { return rig.gait.empty() && std::abs(rig.last_nominal - 0.5) < 1e-12; }));
}
