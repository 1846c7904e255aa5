// The simulator component: reset over DDS.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "sim_test_support.hpp"
#include "snake_dc/runtime/service.hpp"
#include "snake_dc/sim/simulator_component.hpp"
#include "snake_msgs/srv/ResetSimulationPubSubTypes.h"

using namespace snake_dc;
using namespace snake_dc::test;

TEST(SimulatorComponent, ResetRebuildsTheWorldWithoutRestarting) {
  using namespace snake_dc::runtime;
  const std::string ns = "/" + snake_dc::test::fresh("simreset");
  sim::SimulatorComponent component(
      LifecycleNode::Options{"sim", ns, {}, {"world_file:=worlds/peg_array.yaml", "mode:=realtime"}});
  ASSERT_EQ(component.trigger(Transition::kConfigure).callback_return, CallbackReturn::kSuccess)
      << component.last_error();
  ASSERT_EQ(component.trigger(Transition::kActivate).callback_return, CallbackReturn::kSuccess);
  ASSERT_TRUE(snake_dc::test::wait_until([&] { return component.sim_time() > 0.2; }));
  DdsParticipant client_participant(snake_dc::test::fresh("reset_client"));
  ServiceClient<snake_msgs::srv::ResetSimulation_RequestPubSubType, snake_msgs::srv::ResetSimulation_ResponsePubSubType>
      client(client_participant, ns + "/sim/reset");
  ASSERT_TRUE(client.wait_for_service(std::chrono::milliseconds(5000)));
  snake_msgs::srv::ResetSimulation_Request request;
  request.seed(11);
  request.random_start(true);
  auto reply = client.call(request, std::chrono::milliseconds(10000));
  ASSERT_TRUE(reply);
  EXPECT_TRUE(reply->success()) << reply->message();
  EXPECT_EQ(reply->message().rfind("start (", 0), 0u) << reply->message();
  EXPECT_LT(component.sim_time(), 0.2);  // sim time restarted
  EXPECT_EQ(component.state(), State::kActive);
  ASSERT_TRUE(snake_dc::test::wait_until([&] { return component.sim_time() > 0.1; }));  // and runs on
}
