#pragma once
// `snakectl param list|get|set|dump|describe NODE ...`: a node's parameters through its
// rcl_interfaces services, printed as `ros2 param` prints them.

#include <chrono>
#include <string>

#include "rcl_interfaces/msg/ParameterValue.h"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/service.hpp"

namespace snake_dc::snakectl {

/// Where and how snakectl calls a node's services.
struct ServiceTarget {
  runtime::DdsParticipant& participant;
  std::chrono::milliseconds timeout;
  runtime::ServiceFormat format;  ///< --rmw: rmw_fastrtps' or rmw_cyclonedds' wire format
};

/// `ros2 param set`'s reading of a value: YAML true/false, integer, float, [lists], else a string.
rcl_interfaces::msg::ParameterValue parse_parameter_value(const std::string& text);
/// `ros2 param get`'s line for a value ("Double value is: 0.5").
std::string describe_value(const rcl_interfaces::msg::ParameterValue& value);

/// The verbs; each returns the exit code (1 when the node does not answer or refuses).
int param_list(const ServiceTarget& target, const std::string& node);
int param_get(const ServiceTarget& target, const std::string& node, const std::string& name);
int param_set(const ServiceTarget& target, const std::string& node, const std::string& name, const std::string& value);
int param_dump(const ServiceTarget& target, const std::string& node);
int param_describe(const ServiceTarget& target, const std::string& node, const std::string& name);

}  // namespace snake_dc::snakectl
