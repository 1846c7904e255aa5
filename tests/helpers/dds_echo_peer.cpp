// Test peer: republishes every JointState from topic argv[1] on topic argv[2] until SIGTERM.
#include <csignal>
#include <iostream>

#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/runtime/component_main.hpp"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/subscription.hpp"

using namespace snake_dc::runtime;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: dds_echo_peer IN_TOPIC OUT_TOPIC\n";
    return 2;
  }
  block_termination_signals();
  DdsParticipant participant("dds_echo_peer");
  Publisher<sensor_msgs::msg::JointStatePubSubType> pub(participant, argv[2], QosProfile::reliable_default());
  Subscription<sensor_msgs::msg::JointStatePubSubType> sub(
      participant, argv[1], QosProfile::reliable_default(),
      [&](const sensor_msgs::msg::JointState& js, const auto&) { pub.publish(js); });
  wait_for_termination_signal();
  return 0;
}
