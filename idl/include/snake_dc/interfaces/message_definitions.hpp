#pragma once
/// The ROS 2 message definition text of each message type of the project's IDL (generated at build
/// time by idl/ros2_message_definitions.py): the .msg form with its dependencies appended after a
/// line of '=' and "MSG: pkg/Name", as rosbag2 stores a channel's `ros2msg` schema in MCAP.

#include <string>

namespace snake_dc::interfaces {

/// The definition of "pkg/msg/Name" ("sensor_msgs/msg/JointState"), or nullptr when unknown.
const std::string* ros2_message_definition(const std::string& ros_type);

}  // namespace snake_dc::interfaces
