// Hostile DDS input: a participant publishes malformed samples on every topic the components
// subscribe to while the real chain (simulator, HAL, controller, in one process) runs. Each is
// refused and counted, none is applied, nothing crashes, and the legitimate stream keeps going.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <mutex>

#include "../helpers/test_support.hpp"
#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_dc/sim/simulator_component.hpp"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"
#include "snake_msgs/msg/ModuleCommandArrayPubSubTypes.h"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"

using namespace snake_dc;
using namespace snake_dc::runtime;
using snake_dc::test::fresh;
using snake_dc::test::wait_until;
using std::chrono::milliseconds;

namespace {

struct Chain {
  std::string ns = "/" + fresh("hostile");
  sim::SimulatorComponent simulator{{"sim", ns, {}, {"world_file:=worlds/flat.yaml", "mode:=realtime"}}};
  // Timeouts of 2 s, not 0.25 and 0.1: what is checked is what the hostile samples do, and on a
  // loaded host a starved simulator's 0.25 s gap faulted the HAL (resetting its counters).
  hal::HalComponent hal{{"hal", ns, {}, {"configure_timeout:=5.0", "module_timeout:=2.0"}}};
  controller::ControllerComponent controller{
      {"controller", ns, {}, {"friction_calibration:=none", "state_timeout:=2.0"}}};
  bool up() {
    for (LifecycleNode* n : std::initializer_list<LifecycleNode*>{&simulator, &hal, &controller})
      if (n->trigger(Transition::kConfigure).callback_return != CallbackReturn::kSuccess) return false;
    for (LifecycleNode* n : std::initializer_list<LifecycleNode*>{&controller, &hal, &simulator})
      if (n->trigger(Transition::kActivate).callback_return != CallbackReturn::kSuccess) return false;
    return true;
  }
};

sensor_msgs::msg::JointState joint_state(std::size_t n, double t, double value = 0.0) {
  sensor_msgs::msg::JointState s;
  s.header().stamp(from_ns(static_cast<std::int64_t>(t * 1e9)));
  s.position(std::vector<double>(n, value));
  s.effort(std::vector<double>(n, 0.0));
  return s;
}

snake_msgs::msg::JointCommand joint_command(std::size_t n, double value) {
  snake_msgs::msg::JointCommand c;
  c.position(std::vector<double>(n, value));
  return c;
}

}  // namespace

TEST(HostileInput, EveryMalformedSampleIsRefusedAndCountedAndTheGaitGoesOn) {
  Chain chain;
  ASSERT_TRUE(chain.up()) << chain.simulator.last_error() << chain.hal.last_error() << chain.controller.last_error();
  ASSERT_TRUE(wait_until([&] { return chain.simulator.sim_time() > 0.5; }, milliseconds(20000)));
  DdsParticipant attacker(fresh("attacker"));
  const auto reliable = QosProfile::reliable_default();
  Publisher<sensor_msgs::msg::JointStatePubSubType> states(attacker, topic_to_dds(chain.ns + "/joint_states"),
                                                           reliable);
  Publisher<snake_msgs::msg::JointCommandPubSubType> commands(attacker, topic_to_dds(chain.ns + "/joint_commands"),
                                                              reliable);
  Publisher<snake_msgs::msg::ModuleCommandArrayPubSubType> module_commands(
      attacker, topic_to_dds(chain.ns + "/module_commands"), reliable);
  Publisher<snake_msgs::msg::ModuleFeedbackArrayPubSubType> feedback(
      attacker, topic_to_dds(chain.ns + "/module_feedback"), reliable);
  ASSERT_TRUE(wait_until([&] {
    return states.matched() > 0 && commands.matched() > 0 && module_commands.matched() > 0 && feedback.matched() > 0;
  }));
  // A writer can see its reader before the reader sees it, and a best-effort reader drops what
  // came earlier: send one bad sample per topic until it is counted, then count exactly.
  auto until_counted = [](const std::function<void()>& send, const std::function<std::uint64_t()>& count) {
    const auto before = count();
    return wait_until(
        [&] {
          if (count() > before) return true;
          send();
          return false;
        },
        milliseconds(10000));
  };
  ASSERT_TRUE(until_counted([&] { states.publish(joint_state(16, 1e3, std::nan(""))); },
                            [&] { return std::uint64_t{chain.controller.rejected_joint_states()}; }));
  ASSERT_TRUE(until_counted([&] { commands.publish(joint_command(16, std::nan(""))); },
                            [&] { return chain.hal.counters().rejected_non_finite; }));
  snake_msgs::msg::ModuleFeedbackArray unknown_ids;
  unknown_ids.modules().resize(1);
  unknown_ids.modules()[0].id(99);
  ASSERT_TRUE(
      until_counted([&] { feedback.publish(unknown_ids); }, [&] { return chain.hal.counters().rejected_feedback; }));
  snake_msgs::msg::ModuleCommandArray unknown_module;
  unknown_module.modules().resize(1);
  unknown_module.modules()[0].id(99);
  ASSERT_TRUE(until_counted([&] { module_commands.publish(unknown_module); },
                            [&] { return chain.simulator.rejected_commands(); }));
  const auto controller_before = chain.controller.rejected_joint_states();
  const auto hal_before = chain.hal.counters();
  const std::uint64_t forwarded_before = hal_before.commands_forwarded;

  // Controller input: wrong lengths (0, 15, 17, a million), NaN, inf, stamps from the past and the future.
  for (std::size_t n : {0u, 15u, 17u, 1000000u}) states.publish(joint_state(n, 1e3));
  states.publish(joint_state(16, 1e3, std::nan("")));
  states.publish(joint_state(16, 1e3, INFINITY));
  states.publish(joint_state(16, 0.0));  // earlier than the controller's last step
  states.publish(joint_state(16, 1e6));  // far ahead: taken, it would make every real state "past"
  ASSERT_TRUE(wait_until([&] { return chain.controller.rejected_joint_states() == controller_before + 8; },
                         milliseconds(10000)))
      << chain.controller.rejected_joint_states() - controller_before;

  // HAL input: joint commands of wrong lengths and NaN/inf, each counted.
  for (std::size_t n : {0u, 15u, 17u, 1000000u}) commands.publish(joint_command(n, 0.1));
  commands.publish(joint_command(16, std::nan("")));
  commands.publish(joint_command(16, -INFINITY));
  ASSERT_TRUE(wait_until([&] {
    const auto c = chain.hal.counters();
    return c.rejected_wrong_length == hal_before.rejected_wrong_length + 4 &&
           c.rejected_non_finite == hal_before.rejected_non_finite + 2;
  })) << chain.hal.counters().rejected_wrong_length - hal_before.rejected_wrong_length
      << " wrong lengths, " << chain.hal.counters().rejected_non_finite - hal_before.rejected_non_finite
      << " non-finite";

  // Then a 10 kHz flood of NaN for 0.3 s. The HAL reads commands best effort (sensor data): on a
  // loaded host some may be dropped before it takes them (its shared-memory queue holds 512), so
  // the count is not exact; every one it takes is refused and counted, and none reaches the
  // modules (the simulator refuses a non-finite module command, and would count it).
  const auto flood_before = chain.hal.counters();
  const auto sim_refused_before_flood = chain.simulator.rejected_commands();
  std::uint64_t flood = 0;
  for (const auto end = std::chrono::steady_clock::now() + milliseconds(300); std::chrono::steady_clock::now() < end;) {
    commands.publish(joint_command(16, std::nan("")));
    ++flood;
    std::this_thread::sleep_for(std::chrono::microseconds(100));  // the flood's pace (10 kHz), not a wait
  }
  // Taken until nothing more comes for 0.5 s (or all of it came).
  std::uint64_t taken = 0;
  auto quiet_since = std::chrono::steady_clock::now();
  wait_until(
      [&] {
        const std::uint64_t now_taken = chain.hal.counters().rejected_non_finite - flood_before.rejected_non_finite;
        if (now_taken != taken) quiet_since = std::chrono::steady_clock::now();
        taken = now_taken;
        return taken == flood || std::chrono::steady_clock::now() - quiet_since >= milliseconds(500);
      },
      milliseconds(10000));
  const auto after_flood = chain.hal.counters();  // one snapshot, under the HAL's lock
  std::printf("flood: %llu of %llu NaN commands taken by the HAL, every one refused\n",
              static_cast<unsigned long long>(taken), static_cast<unsigned long long>(flood));
  EXPECT_GT(taken, 0u);
  EXPECT_LE(taken, flood);
  EXPECT_EQ(after_flood.commands_received - flood_before.commands_received,
            (after_flood.commands_forwarded - flood_before.commands_forwarded) +
                (after_flood.rejected_non_finite - flood_before.rejected_non_finite) +
                (after_flood.rejected_wrong_length - flood_before.rejected_wrong_length) +
                (after_flood.rejected_out_of_order - flood_before.rejected_out_of_order))
      << "a command taken during the flood neither forwarded nor refused";
  EXPECT_EQ(chain.simulator.rejected_commands(), sim_refused_before_flood) << "a refused command reached the modules";

  // HAL input from the bus side: feedback with unknown, duplicated and NaN modules.
  snake_msgs::msg::ModuleFeedbackArray bad;
  bad.modules().resize(16);
  for (std::uint16_t i = 0; i < 16; ++i) bad.modules()[i].id(static_cast<std::uint16_t>(i + 1));
  bad.modules()[3].id(99);  // unknown id (and id 4 missing)
  feedback.publish(bad);
  bad.modules()[3].id(3);  // id 3 twice
  feedback.publish(bad);
  bad.modules()[3].id(4);
  bad.modules()[5].output_angle(std::nan(""));
  feedback.publish(bad);
  ASSERT_TRUE(wait_until([&] { return chain.hal.counters().rejected_feedback == hal_before.rejected_feedback + 3; },
                         milliseconds(10000)))
      << chain.hal.counters().rejected_feedback - hal_before.rejected_feedback;

  // Simulator input: module commands with NaN, an unknown id, a bad mode, a zero torque limit.
  const auto sim_before = chain.simulator.rejected_commands();
  snake_msgs::msg::ModuleCommandArray mc;
  mc.modules().resize(4);
  mc.modules()[0].id(1);
  mc.modules()[0].position(std::nan(""));
  mc.modules()[0].torque_limit(5.0);
  mc.modules()[1].id(99);
  mc.modules()[1].torque_limit(5.0);
  mc.modules()[2].id(2);
  mc.modules()[2].mode(7);
  mc.modules()[2].torque_limit(5.0);
  mc.modules()[3].id(3);
  mc.modules()[3].torque_limit(0.0);
  module_commands.publish(mc);
  ASSERT_TRUE(wait_until([&] { return chain.simulator.rejected_commands() >= sim_before + 4; }, milliseconds(10000)));

  // Nothing of it was applied and the legitimate stream kept going: commands still reach the
  // modules, the controller is not holding, the HAL is not faulted, every joint is finite.
  const double t = chain.simulator.sim_time();
  ASSERT_TRUE(wait_until([&] { return chain.simulator.sim_time() > t + 0.5; }, milliseconds(20000)));
  EXPECT_GT(chain.hal.counters().commands_forwarded, forwarded_before + 50);
  EXPECT_FALSE(chain.controller.holding());
  EXPECT_EQ(chain.hal.state(), State::kActive);
  EXPECT_EQ(chain.controller.state(), State::kActive);
  for (double q : chain.simulator.joint_positions()) EXPECT_TRUE(std::isfinite(q));

  // A velocity command with a NaN: refused and counted, as every other hostile input.
  Publisher<geometry_msgs::msg::TwistPubSubType> cmd_vel(attacker, topic_to_dds(chain.ns + "/cmd_vel"),
                                                         QosProfile::reliable_default());
  geometry_msgs::msg::Twist twist;
  twist.linear().x(std::nan(""));
  ASSERT_TRUE(wait_until([&] {
    cmd_vel.publish(twist);
    return chain.controller.rejected_cmd_vel() >= 1;
  }));

  // What was counted is reported on /diagnostics, the ROS convention, per node and key.
  std::mutex m;
  std::map<std::string, std::map<std::string, std::string>> seen;  // node -> key -> value
  Subscription<diagnostic_msgs::msg::DiagnosticArrayPubSubType> diagnostics(
      attacker, topic_to_dds("/diagnostics"), QosProfile::reliable_default(), [&](const auto& a, const auto&) {
        std::lock_guard<std::mutex> lock(m);
        for (const auto& status : a.status())
          for (const auto& kv : status.values()) seen[status.name()][kv.key()] = kv.value();
      });
  auto reported = [&](const LifecycleNode& node, const std::string& key, std::uint64_t value) {
    std::lock_guard<std::mutex> lock(m);
    const auto it = seen.find(node.fqn());
    return it != seen.end() && it->second.count(key) && it->second.at(key) == std::to_string(value);
  };
  EXPECT_TRUE(wait_until(
      [&] { return reported(chain.controller, "rejected_joint_states", chain.controller.rejected_joint_states()); },
      milliseconds(5000)));
  EXPECT_TRUE(
      wait_until([&] { return reported(chain.controller, "rejected_cmd_vel", chain.controller.rejected_cmd_vel()); },
                 milliseconds(5000)));
  EXPECT_TRUE(
      wait_until([&] { return reported(chain.hal, "rejected_feedback", chain.hal.counters().rejected_feedback); },
                 milliseconds(5000)));
  EXPECT_TRUE(
      wait_until([&] { return reported(chain.simulator, "rejected_commands", chain.simulator.rejected_commands()); },
                 milliseconds(5000)));
  EXPECT_TRUE(
      wait_until([&] { return reported(chain.controller, "malformed_service_requests", 0); }, milliseconds(5000)));
}
