#pragma once
/// The controller component's DDS endpoints (private to components/controller/component/src):
/// shared by the component's lifecycle (controller_component.cpp) and its loop (controller_loop.cpp).

#include <memory>

#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "sensor_msgs/msg/JoyPubSubTypes.h"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/runtime/lifecycle_publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/GaitCommandPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"

namespace snake_dc::controller {

using namespace snake_dc::runtime;

struct ControllerComponent::Endpoints {
  explicit Endpoints(ControllerComponent& c)
      : commands(c, topic_to_dds(c.resolve("joint_commands")), QosProfile::sensor_data()),
        state(c, topic_to_dds(c.resolve("controller_state")), QosProfile::sensor_data()) {}
  // Outputs only while active (a deactivated controller commands nothing).
  LifecyclePublisher<snake_msgs::msg::JointCommandPubSubType> commands;
  LifecyclePublisher<snake_msgs::msg::ControllerStatePubSubType> state;
  // Before the readers: destroyed after them, so a joint-state callback still running while the
  // readers go (it publishes outside mutex_) has its messages and writers to the end.
  snake_msgs::msg::JointCommand command_msg;
  snake_msgs::msg::ControllerState state_msg;
  Eigen::VectorXd angles, torques;
  std::unique_ptr<Subscription<sensor_msgs::msg::JointStatePubSubType>> joint_states;
  std::unique_ptr<Subscription<snake_msgs::msg::GaitCommandPubSubType>> gait;
  std::unique_ptr<Subscription<geometry_msgs::msg::TwistPubSubType>> cmd_vel;
  std::unique_ptr<Subscription<sensor_msgs::msg::JoyPubSubType>> joy;
  std::unique_ptr<Subscription<geometry_msgs::msg::PoseStampedPubSubType>> goal_pose;  // reset before traverse_
};

}  // namespace snake_dc::controller
