// The HAL against the DART simulator over DDS, in one process: module checks, joint states,
// commands reaching the modules, and the module-timeout fault.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <mutex>

#include "../helpers/test_support.hpp"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/hal/hal_component.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/sim/simulator_component.hpp"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"

using namespace snake_dc;
using namespace snake_dc::runtime;
using snake_dc::test::fresh;
using snake_dc::test::wait_until;

namespace {
LifecycleNode::Options sim_options(const std::string& ns) {
  return {"sim", ns, {}, {"world_file:=worlds/flat.yaml", "mode:=lockstep"}};
}
}  // namespace

TEST(HalWithSimulator, StatesFlowAndCommandsArrive) {
  const std::string ns = "/" + fresh("halsim");
  sim::SimulatorComponent simulator(sim_options(ns));
  hal::HalComponent hal(LifecycleNode::Options{"hal", ns, {}, {"configure_timeout:=5.0"}});
  ASSERT_EQ(simulator.trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess)
      << simulator.last_error();
  ASSERT_EQ(hal.trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess) << hal.last_error();
  // A minimal controller: answer every joint state with joint 0 at 0.4 rad.
  DdsParticipant peer(fresh("halsim_peer"));
  Publisher<snake_msgs::msg::JointCommandPubSubType> commands(peer, topic_to_dds(ns + "/joint_commands"),
                                                              QosProfile::sensor_data());
  std::mutex m;
  double q0 = 0.0;
  std::size_t states = 0;
  Subscription<sensor_msgs::msg::JointStatePubSubType> js(peer, topic_to_dds(ns + "/joint_states"),
                                                          QosProfile::sensor_data(),
                                                          [&](const sensor_msgs::msg::JointState& s, const auto&) {
                                                            {
                                                              std::lock_guard<std::mutex> lock(m);
                                                              q0 = s.position()[0];
                                                              ++states;
                                                            }
                                                            snake_msgs::msg::JointCommand c;
                                                            c.header(s.header());
                                                            std::vector<double> q(16, 0.0);
                                                            q[0] = 0.4;
                                                            c.position(q);
                                                            commands.publish(c);
                                                          });
  ASSERT_TRUE(wait_until([&] { return commands.matched() > 0; }));
  ASSERT_EQ(hal.trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_EQ(simulator.trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(wait_until([&] { return simulator.sim_time() > 1.5; }, std::chrono::milliseconds(30000)));
  {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_NEAR(q0, 0.4, 0.03);  // the command reached module 1 through HAL, bus and simulator
    EXPECT_GT(states, 250u);     // lockstep: one state per 5 ms of sim time
  }
  EXPECT_GT(hal.counters().commands_forwarded, 250u);
  // The simulator goes away: the HAL faults, stops commanding and ends unconfigured.
  simulator.trigger(Transition::kDeactivate);
  simulator.trigger(Transition::kCleanup);
  ASSERT_TRUE(wait_until([&] { return hal.state() == State::kUnconfigured; }, std::chrono::milliseconds(5000)));
  EXPECT_NE(hal.last_error().find("module fault: no module feedback"), std::string::npos) << hal.last_error();
}

TEST(HalWithSimulator, ConfigureFailsNamingUnexpectedModules) {
  const std::string ns = "/" + fresh("halsim_ids");
  sim::SimulatorComponent simulator(sim_options(ns));
  ASSERT_EQ(simulator.trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess);
  hal::HalComponent hal(LifecycleNode::Options{"hal", ns, {}, {"module_count:=14"}});
  EXPECT_EQ(hal.trigger(Transition::kConfigure).callback_return, CallbackReturn::kFailure);
  EXPECT_EQ(hal.state(), State::kUnconfigured);
  EXPECT_EQ(hal.last_error(), "modules do not match the calibration: unexpected module ids: 15, 16");
}

TEST(HalWithSimulator, ConfigureFailsWhenNoModuleAnswers) {
  hal::HalComponent hal(LifecycleNode::Options{"hal", "/" + fresh("nobody"), {}, {"configure_timeout:=0.3"}});
  EXPECT_EQ(hal.trigger(Transition::kConfigure).callback_return, CallbackReturn::kFailure);
  EXPECT_NE(hal.last_error().find("no module answered on"), std::string::npos) << hal.last_error();
}

TEST(HalWithSimulator, ThePublishedRobotPresetHasTheRealJointStiffnessAndOneSpringOnBothSides) {
  // params/sim_sea_snake_actuator.yaml claims: spring 8 N·m/rad and a joint stiffness of 5 N·m/rad
  // (HEBI's strategy-3 positionKp) from a motor loop in series with the spring.
  const auto sim_setup = sim::simulator_setup_from(Parameters::load(
      sim::declare_simulator_parameters(), {test::source("config/params/sim_sea_snake_actuator.yaml")}, "/snake/sim"));
  const modules::SeaActuatorParams& a = sim_setup.params.actuator;
  EXPECT_EQ(a.spring_stiffness, 8.0);
  modules::SeaActuatorState s;
  double torque = 0.0;
  for (int k = 0; k < 20000; ++k)
    torque = modules::step_actuator(a, s, 0.0, 0.0, false, 0.1, 0.0, 0.001);  // output held at 0.1 rad
  EXPECT_NEAR(torque / -0.1, 5.0, 1e-6);
  // The HAL reads torque with the same spring.
  const auto hal_setup = hal::hal_setup_from(Parameters::load(
      hal::declare_hal_parameters(), {}, "/snake/hal", {"calibration_file:=calibration/sea_snake_spring8.yaml"}));
  ASSERT_EQ(hal_setup.calibration.modules.size(), 16u);
  for (const auto& m : hal_setup.calibration.modules) EXPECT_EQ(m.spring_stiffness, a.spring_stiffness);
  // The published totals: 1.174 m and 3.657 kg (CMU SEA Snake specification), read off the URDF
  // (each link's collision cylinder and inertial mass).
  std::ifstream in(sim_setup.params.robot_urdf);
  const std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto sum_of = [&](const std::string& key, const std::string& after) {
    double sum = 0.0;
    for (std::size_t at = urdf.find(after); at != std::string::npos; at = urdf.find(after, at + 1)) {
      const std::size_t v = urdf.find(key, at) + key.size();
      sum += std::stod(urdf.substr(v, urdf.find('"', v) - v));
    }
    return sum;
  };
  EXPECT_NEAR(sum_of("<mass value=\"", "<inertial>"), 3.657, 1e-9);
  EXPECT_NEAR(sum_of("length=\"", "<collision>"), 1.174, 1e-9);
}
