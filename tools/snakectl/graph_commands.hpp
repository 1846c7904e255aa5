#pragma once
/// snakectl's commands that look at the running graph through one discovery participant:
/// lifecycle, node, topic (list, echo, hz) and security generate_policy, each printing as its
/// `ros2` counterpart does and returning the exit code.

#include <atomic>
#include <chrono>
#include <optional>
#include <string>

#include "graph_discovery.hpp"
#include "lifecycle_msgs/srv/GetAvailableTransitionsPubSubTypes.h"
#include "param_commands.hpp"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/service.hpp"
#include "snake_dc/runtime/subscription.hpp"

namespace snake_dc::snakectl {

/// The options every graph command shares (the command line's global ones and a few flags).
struct GraphOptions {
  double timeout = 5.0;  ///< s to wait for discovery and replies
  std::string ns = "/snake";
  bool once = false;   ///< echo: exit after the first message
  bool types = false;  ///< topic list: show types
  int count = 0;       ///< hz: reports before exiting (0: until Ctrl-C)
  runtime::ServiceFormat format = runtime::ServiceFormat::kFastrtps;
};

/// Set from a signal handler: echo, hz and generate_policy end.
std::atomic<bool>& graph_interrupted();

struct AnySubscription;

class GraphCommands {
 public:
  explicit GraphCommands(GraphOptions options);
  ~GraphCommands();

  /// The node's full name: `node` if absolute, else under the namespace.
  std::string node_name(const std::string& node) const;
  /// The topic's full name, resolved as rclcpp would for a node "snakectl" in the namespace.
  std::string topic_name(const std::string& topic) const;
  /// What the parameter commands call services with.
  ServiceTarget services();

  int lifecycle_get(const std::string& node);
  int lifecycle_list(const std::string& node);
  int lifecycle_set(const std::string& node, const std::string& requested);
  /// The nodes ros_discovery_info announces (only those with lifecycle services if asked).
  int node_list(bool lifecycle_only);
  int node_info(const std::string& fqn);
  int topic_list();
  int topic_echo(const std::string& topic);
  int topic_hz(const std::string& topic);
  /// `ros2 security generate_policy`: the graph, once it has not changed for 3 s (at most 30 s).
  int generate_policy(const std::string& file);

 private:
  std::chrono::milliseconds timeout() const;
  int not_found(const std::string& node);
  std::optional<lifecycle_msgs::srv::GetAvailableTransitions_Response> transitions(const std::string& node);
  void spin_discovery();
  std::unique_ptr<AnySubscription> subscribe(const std::string& topic,
                                             std::function<void(const std::string&)> on_sample, int& error);

  GraphOptions options_;
  tools::GraphDiscovery discovery_;
  runtime::DdsParticipant participant_;
  runtime::Subscription<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType> discovery_info_;
};

}  // namespace snake_dc::snakectl
