#pragma once
/// A node's parameters as rclcpp offers them to ROS 2 tools (`ros2 param list|get|set|dump|describe`).
///
/// Services (<node> = fully qualified name; rcl_interfaces/srv/*, either rmw's wire format):
///   <node>/list_parameters, <node>/describe_parameters, <node>/get_parameters,
///   <node>/get_parameter_types, <node>/set_parameters, <node>/set_parameters_atomically
/// Publishes /parameter_events (rcl_interfaces/msg/ParameterEvent; reliable, keep last 1000):
///   the declared parameters as new_parameters when the node starts, changed_parameters on a set.
/// Rules of a set (rclcpp's, plus the lifecycle): the parameter must be declared, of its type
/// (an integer is taken for a double, as in the files), in its range. While unconfigured any
/// parameter may be set and is read at the next configure; while inactive or active only those
/// declared changes_live(), which the component applies at once; the others are read-only then,
/// refused with the reason. A set value outlives later configures (as a set value in rclcpp does).
/// Reads answer on the DDS listener thread; sets run on the node's worker, between transitions.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rcl_interfaces/msg/ListParametersResult.h"
#include "rcl_interfaces/msg/Parameter.h"
#include "rcl_interfaces/msg/ParameterDescriptor.h"
#include "rcl_interfaces/msg/ParameterValue.h"
#include "snake_dc/runtime/lifecycle_state_machine.hpp"
#include "snake_dc/runtime/parameters.hpp"

namespace snake_dc::runtime {

class LifecycleNode;

/// rcl_interfaces/msg/ParameterType of a declared type.
std::uint8_t to_ros_parameter_type(ParameterType type);
/// The message of a value.
rcl_interfaces::msg::ParameterValue to_msg(const ParameterValue& value);
/// The value a message carries, if it is of a type parameters here can have.
std::optional<ParameterValue> from_msg(const rcl_interfaces::msg::ParameterValue& message);
/// The descriptor ROS 2 tools show: type, description, ranges, constraints, read_only now.
rcl_interfaces::msg::ParameterDescriptor to_msg(const ParameterDescriptor& d, bool read_only);
/// Whether `d` is read-only in state `state` (not changes_live() while inactive or active).
bool is_read_only(const ParameterDescriptor& d, State state);

/// rclcpp's list_parameters: the declared names under `prefixes` (all when empty) at most `depth`
/// dots below them (0: any depth), and the prefixes of the names listed.
rcl_interfaces::msg::ListParametersResult list_parameters(const ParameterDeclarations& declarations,
                                                          const std::vector<std::string>& prefixes,
                                                          std::uint64_t depth);

/// The value to store for a requested change in state `state`, or nullopt with `why` set to the
/// reason it is refused (undeclared, wrong type, out of range, read-only now, not settable).
std::optional<ParameterValue> accept_parameter_change(const ParameterDeclarations& declarations,
                                                      const rcl_interfaces::msg::Parameter& change, State state,
                                                      std::string& why);

/// The DDS side: the six services and /parameter_events of one node.
class ParameterServices {
 public:
  explicit ParameterServices(LifecycleNode& node);
  ~ParameterServices();
  ParameterServices(const ParameterServices&) = delete;
  ParameterServices& operator=(const ParameterServices&) = delete;
  /// Requests dropped because they did not decode, over all six services.
  std::uint64_t malformed_requests() const;

 private:
  struct Endpoints;
  std::unique_ptr<Endpoints> endpoints_;
};

}  // namespace snake_dc::runtime
