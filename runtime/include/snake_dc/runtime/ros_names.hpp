#pragma once
/// The ROS 2 name mapping, in one place: ROS names -> DDS topic names (as rmw_fastrtps maps them).

#include <string>
#include <string_view>

namespace snake_dc::runtime {

/// Resolves a ROS name against a namespace and node: "/abs" stays, "rel" -> "<ns>/rel",
/// "~/x" -> "<ns>/<node>/x". The result starts with '/' and has no trailing '/'.
std::string resolve_name(std::string_view ns, std::string_view node, std::string_view name);

/// Normalises a namespace: "" or "/" -> "", "snake" or "/snake/" -> "/snake".
std::string normalize_namespace(std::string_view ns);

/// Fully qualified node name: "/snake" + "controller" -> "/snake/controller".
std::string node_fqn(std::string_view ns, std::string_view node);

/// DDS topic of a ROS topic: "/snake/joint_states" -> "rt/snake/joint_states".
std::string topic_to_dds(std::string_view ros_topic);
/// DDS topic of a service's requests: "/snake/ctl/get_state" -> "rq/snake/ctl/get_stateRequest".
std::string service_request_to_dds(std::string_view ros_service);
/// DDS topic of a service's replies: "/snake/ctl/get_state" -> "rr/snake/ctl/get_stateReply".
std::string service_reply_to_dds(std::string_view ros_service);
/// Back from a DDS topic name to the ROS name ("rt/a/b" -> "/a/b"); empty if not a ROS topic.
std::string dds_to_topic(std::string_view dds_topic);
/// Back from a service's request topic to its name ("rq/a/bRequest" -> "/a/b"); empty otherwise.
std::string dds_request_to_service(std::string_view dds_topic);

/// ROS type of a DDS type name: "sensor_msgs::msg::dds_::JointState_" -> "sensor_msgs/msg/JointState".
std::string dds_type_to_ros(std::string_view dds_type);
/// DDS type name of a ROS type: "sensor_msgs/msg/JointState" -> "sensor_msgs::msg::dds_::JointState_".
std::string ros_type_to_dds(std::string_view ros_type);

/// Checks a ROS name's characters ([A-Za-z0-9_/~], no "//"); empty string when valid.
std::string name_error(std::string_view name);
/// Checks a node's own name: a valid ROS name without '/' (it is not a path); empty when valid.
std::string node_name_error(std::string_view name);

}  // namespace snake_dc::runtime
