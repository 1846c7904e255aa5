#include "graph_commands.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "diagnostic_msgs/msg/DiagnosticArrayPubSubTypes.h"
#include "graph_discovery.hpp"
#include "lifecycle_msgs/msg/TransitionEventPubSubTypes.h"
#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "lifecycle_msgs/srv/GetAvailableTransitionsPubSubTypes.h"
#include "lifecycle_msgs/srv/GetStatePubSubTypes.h"
#include "message_printers.hpp"
#include "param_commands.hpp"
#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/service.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/security/security_policy.hpp"
#include "snake_msgs/msg/BodyStatePubSubTypes.h"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/GaitCommandPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"
#include "snake_msgs/msg/ModuleCommandArrayPubSubTypes.h"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"

namespace snake_dc::snakectl {

namespace fdds = eprosima::fastdds::dds;
using namespace snake_dc::runtime;
using Clock = std::chrono::steady_clock;

std::atomic<bool>& graph_interrupted() {
  static std::atomic<bool> interrupted{false};
  return interrupted;
}

/// A subscription that prints its samples as YAML, whatever the type.
struct AnySubscription {
  virtual ~AnySubscription() = default;
};

namespace {

template <class PST>
struct TypedSubscription : AnySubscription {
  TypedSubscription(DdsParticipant& p, const std::string& topic, const QosProfile& qos,
                    std::function<void(const std::string&)> on_sample)
      : sub(p, topic, qos, [on_sample](const typename PST::type& m, const fdds::SampleInfo&) {
          std::ostringstream out;
          snake_dc::tools::YamlWriter w(out);
          snake_dc::tools::print(w, m);
          on_sample(out.str());
        }) {}
  Subscription<PST> sub;
};

using SubscriptionFactory = std::unique_ptr<AnySubscription> (*)(DdsParticipant&, const std::string&, const QosProfile&,
                                                                 std::function<void(const std::string&)>);

template <class PST>
std::unique_ptr<AnySubscription> make(DdsParticipant& p, const std::string& t, const QosProfile& q,
                                      std::function<void(const std::string&)> f) {
  return std::make_unique<TypedSubscription<PST>>(p, t, q, std::move(f));
}

const std::map<std::string, SubscriptionFactory>& registry() {
  static const std::map<std::string, SubscriptionFactory> r = {
      {"sensor_msgs::msg::dds_::JointState_", &make<sensor_msgs::msg::JointStatePubSubType>},
      {"rosgraph_msgs::msg::dds_::Clock_", &make<rosgraph_msgs::msg::ClockPubSubType>},
      {"lifecycle_msgs::msg::dds_::TransitionEvent_", &make<lifecycle_msgs::msg::TransitionEventPubSubType>},
      {"snake_msgs::msg::dds_::GaitCommand_", &make<snake_msgs::msg::GaitCommandPubSubType>},
      {"snake_msgs::msg::dds_::JointCommand_", &make<snake_msgs::msg::JointCommandPubSubType>},
      {"snake_msgs::msg::dds_::ControllerState_", &make<snake_msgs::msg::ControllerStatePubSubType>},
      {"snake_msgs::msg::dds_::ModuleFeedbackArray_", &make<snake_msgs::msg::ModuleFeedbackArrayPubSubType>},
      {"snake_msgs::msg::dds_::ModuleCommandArray_", &make<snake_msgs::msg::ModuleCommandArrayPubSubType>},
      {"snake_msgs::msg::dds_::BodyState_", &make<snake_msgs::msg::BodyStatePubSubType>},
      {"diagnostic_msgs::msg::dds_::DiagnosticArray_", &make<diagnostic_msgs::msg::DiagnosticArrayPubSubType>},
  };
  return r;
}

}  // namespace

GraphCommands::GraphCommands(GraphOptions options)
    : options_(std::move(options)),
      participant_("snakectl", ParticipantOptions{domain_id_from_environment(), false, &discovery_}),
      discovery_info_(participant_, kRosDiscoveryInfoTopic, QosProfile{true, true, 100},
                      [this](const rmw_dds_common::msg::ParticipantEntitiesInfo& info, const fdds::SampleInfo&) {
                        discovery_.on_discovery_info(info);
                      }) {}
ServiceTarget GraphCommands::services() { return {participant_, timeout(), options_.format}; }

std::chrono::milliseconds GraphCommands::timeout() const {
  return std::chrono::milliseconds(static_cast<long>(options_.timeout * 1000));
}
std::string GraphCommands::node_name(const std::string& node) const {
  return node.front() == '/' ? node : node_fqn(options_.ns, node);
}
std::string GraphCommands::topic_name(const std::string& topic) const {
  return topic.front() == '/' ? topic : resolve_name(options_.ns, "snakectl", topic);
}

int GraphCommands::not_found(const std::string& node) {
  std::cerr << "Node not found: " << node << " (its lifecycle services did not answer within " << options_.timeout
            << " s)\n";
  return 1;
}

int GraphCommands::lifecycle_get(const std::string& node) {
  ServiceClient<lifecycle_msgs::srv::GetState_RequestPubSubType, lifecycle_msgs::srv::GetState_ResponsePubSubType>
      client(participant_, node + "/get_state", options_.format);
  if (!client.wait_for_service(timeout())) return not_found(node);
  auto reply = client.call({}, timeout());
  if (!reply) return not_found(node);
  std::cout << reply->current_state().label() << " [" << int(reply->current_state().id()) << "]\n";
  return 0;
}

std::optional<lifecycle_msgs::srv::GetAvailableTransitions_Response> GraphCommands::transitions(
    const std::string& node) {
  ServiceClient<lifecycle_msgs::srv::GetAvailableTransitions_RequestPubSubType,
                lifecycle_msgs::srv::GetAvailableTransitions_ResponsePubSubType>
      client(participant_, node + "/get_available_transitions", options_.format);
  if (!client.wait_for_service(timeout())) return std::nullopt;
  return client.call({}, timeout());
}

int GraphCommands::lifecycle_list(const std::string& node) {
  auto reply = transitions(node);
  if (!reply) return not_found(node);
  for (const auto& t : reply->available_transitions())
    std::cout << "- " << t.transition().label() << " [" << int(t.transition().id())
              << "]\n\tStart: " << t.start_state().label() << "\n\tGoal: " << t.goal_state().label() << "\n";
  return 0;
}

int GraphCommands::lifecycle_set(const std::string& node, const std::string& requested) {
  auto available = transitions(node);
  if (!available) return not_found(node);
  std::optional<lifecycle_msgs::msg::Transition> chosen;
  for (const auto& t : available->available_transitions())
    if (t.transition().label() == requested || std::to_string(t.transition().id()) == requested)
      chosen = t.transition();
  if (!chosen) {
    std::cerr << "Unknown transition requested, available ones are:\n";
    for (const auto& t : available->available_transitions())
      std::cerr << "- " << t.transition().label() << " [" << int(t.transition().id()) << "]\n";
    return 1;
  }
  ServiceClient<lifecycle_msgs::srv::ChangeState_RequestPubSubType, lifecycle_msgs::srv::ChangeState_ResponsePubSubType>
      client(participant_, node + "/change_state", options_.format);
  if (!client.wait_for_service(timeout())) return not_found(node);
  lifecycle_msgs::srv::ChangeState_Request request;
  request.transition(*chosen);
  // A transition may take a while (configure loads a world): wait at least 60 s for it.
  auto reply = client.call(request, std::max(timeout(), std::chrono::milliseconds(60000)));
  if (!reply) {
    std::cerr << "No reply from " << node << "/change_state\n";
    return 1;
  }
  if (reply->success()) {
    std::cout << "Transitioning successful\n";
    return 0;
  }
  std::cout << "Transitioning failed\n";
  return 1;
}

void GraphCommands::spin_discovery() {
  std::this_thread::sleep_for(std::min(timeout(), std::chrono::milliseconds(1500)));
}

// The nodes ros_discovery_info announces, as `ros2 node list` lists them.
int GraphCommands::node_list(bool lifecycle_only) {
  spin_discovery();
  for (const auto& [fqn, node] : discovery_.nodes()) {
    const std::string get_state = service_request_to_dds(fqn + "/get_state");
    const bool lifecycle =
        std::any_of(node.readers.begin(), node.readers.end(), [&](const auto& e) { return e.topic == get_state; });
    if (!lifecycle_only || lifecycle) std::cout << fqn << "\n";
  }
  return 0;
}

// `ros2 node info`: the node's topics and services, from its endpoint GIDs.
int GraphCommands::node_info(const std::string& fqn) {
  spin_discovery();
  const auto nodes = discovery_.nodes();
  auto it = nodes.find(fqn);
  if (it == nodes.end()) {
    std::cerr << "Unable to find node '" << fqn << "'\n";
    return 1;
  }
  std::map<std::string, std::string> subscribers, publishers, servers, clients;
  auto service_type = [](std::string t) {  // Request_/Response_ -> the service's type
    for (const char* suffix : {"_Request_", "_Response_"})
      if (t.size() > std::strlen(suffix) && t.compare(t.size() - std::strlen(suffix), std::string::npos, suffix) == 0)
        return dds_type_to_ros(t.substr(0, t.size() - std::strlen(suffix)) + "_");
    return dds_type_to_ros(t);
  };
  for (const auto& e : it->second.readers) {
    if (auto topic = dds_to_topic(e.topic); !topic.empty()) subscribers[topic] = dds_type_to_ros(e.type);
    if (auto service = dds_request_to_service(e.topic); !service.empty()) servers[service] = service_type(e.type);
  }
  for (const auto& e : it->second.writers) {
    if (auto topic = dds_to_topic(e.topic); !topic.empty()) publishers[topic] = dds_type_to_ros(e.type);
    if (auto service = dds_request_to_service(e.topic); !service.empty()) clients[service] = service_type(e.type);
  }
  std::cout << fqn << "\n";
  for (const auto& [title, list] : {std::pair{"Subscribers", &subscribers}, std::pair{"Publishers", &publishers},
                                    std::pair{"Service Servers", &servers}, std::pair{"Service Clients", &clients}}) {
    std::cout << "  " << title << ":\n";
    for (const auto& [name, type] : *list) std::cout << "    " << name << ": " << type << "\n";
  }
  std::cout << "  Action Servers:\n  Action Clients:\n";
  return 0;
}

int GraphCommands::topic_list() {
  spin_discovery();
  for (const auto& [dds_topic, type] : discovery_.topics()) {
    const std::string ros = dds_to_topic(dds_topic);
    if (ros.empty()) continue;
    std::cout << ros;
    if (options_.types) std::cout << " [" << dds_type_to_ros(type) << "]";
    std::cout << "\n";
  }
  return 0;
}

// Waits for a writer on the topic, picks a compatible reader QoS, subscribes with the printer.
std::unique_ptr<AnySubscription> GraphCommands::subscribe(const std::string& topic,
                                                          std::function<void(const std::string&)> on_sample,
                                                          int& error) {
  const std::string dds_topic = topic_to_dds(topic);
  const auto deadline = Clock::now() + timeout();
  std::vector<snake_dc::tools::GraphDiscovery::Endpoint> writers;
  while (Clock::now() < deadline && (writers = discovery_.writers(dds_topic)).empty())
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  if (writers.empty()) {
    std::cerr << "No publisher on " << topic << " within " << options_.timeout << " s\n";
    error = 1;
    return nullptr;
  }
  auto it = registry().find(writers.front().type);
  if (it == registry().end()) {
    std::cerr << "Cannot echo type " << dds_type_to_ros(writers.front().type) << " (not known to snakectl)\n";
    error = 1;
    return nullptr;
  }
  QosProfile qos{true, true, 10};
  for (const auto& w : writers) {
    qos.reliable = qos.reliable && w.reliable;
    qos.transient_local = qos.transient_local && w.transient_local;
  }
  return it->second(participant_, dds_topic, qos, std::move(on_sample));
}

int GraphCommands::topic_echo(const std::string& topic) {
  std::mutex m;
  std::atomic<bool> done{false};
  int error = 0;
  auto sub = subscribe(
      topic,
      [&](const std::string& yaml) {
        std::lock_guard<std::mutex> lock(m);
        if (done) return;
        std::cout << yaml << "---" << std::endl;
        if (options_.once) done = true;
      },
      error);
  if (!sub) return error;
  while (!done && !graph_interrupted()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  return 0;
}

int GraphCommands::topic_hz(const std::string& topic) {
  std::mutex m;
  std::vector<double> stamps;  // arrival times of the current window, s
  int error = 0;
  const auto start = Clock::now();
  auto sub = subscribe(
      topic,
      [&](const std::string&) {
        std::lock_guard<std::mutex> lock(m);
        stamps.push_back(std::chrono::duration<double>(Clock::now() - start).count());
      },
      error);
  if (!sub) return error;
  int reports = 0;
  while (!graph_interrupted() && (options_.count == 0 || reports < options_.count)) {
    std::this_thread::sleep_for(std::chrono::seconds(1));
    std::lock_guard<std::mutex> lock(m);
    if (stamps.size() < 2) {
      std::cout << "no new messages" << std::endl;
      continue;
    }
    double min = 1e9, max = 0, sum = 0, sq = 0;
    for (std::size_t i = 1; i < stamps.size(); ++i) {
      const double d = stamps[i] - stamps[i - 1];
      min = std::min(min, d);
      max = std::max(max, d);
      sum += d;
      sq += d * d;
    }
    const double n = static_cast<double>(stamps.size() - 1);
    const double mean = sum / n;
    std::printf("average rate: %.3f\n\tmin: %.6fs max: %.6fs std dev: %.6fs window: %zu\n", 1.0 / mean, min, max,
                std::sqrt(std::max(0.0, sq / n - mean * mean)), stamps.size());
    std::fflush(stdout);
    stamps.erase(stamps.begin(), stamps.end() - 1);
    ++reports;
  }
  return 0;
}

// `ros2 security generate_policy`: the graph, once it has not changed for 3 s (at most 30 s).
int GraphCommands::generate_policy(const std::string& file) {
  std::map<std::string, std::vector<snake_dc::security::ObservedNode>> graph, seen;
  auto key = [](const auto& g) { return snake_dc::security::policy_xml(g); };
  auto stable_since = Clock::now();
  const auto deadline = Clock::now() + std::max(timeout(), std::chrono::milliseconds(30000));
  while (Clock::now() < deadline && Clock::now() - stable_since < std::chrono::seconds(3) && !graph_interrupted()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    graph = discovery_.observed_graph("snakectl");
    if (key(graph) != key(seen)) stable_since = Clock::now(), seen = graph;
  }
  if (graph.empty()) {
    std::cerr << "snakectl: no participant seen within the deadline: nothing to write\n";
    return 1;
  }
  std::ofstream out(file);
  out << key(graph);
  if (!out) {
    std::cerr << "snakectl: cannot write " << file << "\n";
    return 1;
  }
  std::cout << "policy for " << graph.size() << " enclaves written to " << file << "\n";
  return 0;
}

GraphCommands::~GraphCommands() = default;

}  // namespace snake_dc::snakectl
