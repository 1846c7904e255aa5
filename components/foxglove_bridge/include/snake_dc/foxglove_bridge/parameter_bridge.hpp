#pragma once
/// The Foxglove `parameters` capability on the nodes' rcl_interfaces parameter services: a
/// parameter is named "<node fqn>.<name>" ("/snake/controller.strategy"), as foxglove_bridge
/// names ROS 2 parameters; values in the protocol's JSON form (doubles and double arrays typed
/// "float64" / "float64_array" so 1.0 stays a double).

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "rcl_interfaces/msg/ParameterValue.h"
#include "snake_dc/foxglove_bridge/foxglove_protocol.hpp"
#include "snake_dc/runtime/dds_participant.hpp"

namespace snake_dc::foxglove {

/// {"value": ..., "type": ...?} of a ROS parameter value (type 0, not set: no value).
nlohmann::json to_json(const rcl_interfaces::msg::ParameterValue& value);
/// The ROS value of a protocol value and its optional type hint; throws std::invalid_argument why.
rcl_interfaces::msg::ParameterValue from_json(const nlohmann::json& value, const std::string& type_hint);

class ParameterBridge {
 public:
  explicit ParameterBridge(runtime::DdsParticipant& participant,
                           std::chrono::milliseconds timeout = std::chrono::milliseconds(3000));
  ~ParameterBridge();
  /// A node with parameter services (thread safe).
  void add_node(const std::string& fqn);
  /// The values of `names` ("node.name"; empty: every parameter of every node), in the
  /// protocol's parameterValues form; names of no node or that fail are left out.
  nlohmann::json get(const std::vector<std::string>& names);
  /// Sets each parameter through its node's set_parameters; the values after, and the
  /// reasons of those refused ("" when all were set).
  std::pair<nlohmann::json, std::string> set(const std::vector<ParameterSetting>& parameters);
  /// Every parameter of `node` as its describe_parameters gives it: [{name, type (the protocol's
  /// type names), description, read_only, choices (from "one of: ..."), range [from, to]?}];
  /// nullopt when the node does not answer within `timeout`. Its own service clients: safe
  /// beside get() and set() on another thread.
  std::optional<nlohmann::json> describe(const std::string& node, std::chrono::milliseconds timeout);

 private:
  struct Clients;
  struct DescribeClients;
  Clients* clients_of(const std::string& node);

  runtime::DdsParticipant& participant_;
  std::chrono::milliseconds timeout_;
  std::mutex mutex_;
  std::set<std::string> nodes_;
  std::map<std::string, std::unique_ptr<Clients>> clients_;  // made on first use, by the caller's thread
  std::map<std::string, std::unique_ptr<DescribeClients>> describe_clients_;  // describe()'s, its thread's
};

}  // namespace snake_dc::foxglove
