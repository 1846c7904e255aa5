// snakectl: the operator's command line, modelled on the `ros2` CLI.
//   snakectl lifecycle get NODE            -> "unconfigured [1]"
//   snakectl lifecycle set NODE TRANSITION -> "Transitioning successful" (exit 1 otherwise)
//   snakectl lifecycle list NODE           -> available transitions
//   snakectl lifecycle nodes               -> nodes with lifecycle services
//   snakectl node list | info NODE         -> nodes from ros_discovery_info, as `ros2 node`
//   snakectl param list|dump NODE, get|describe NODE NAME, set NODE NAME VALUE  (as `ros2 param`)
//   snakectl topic list [-t]
//   snakectl topic echo TOPIC [--once]
//   snakectl topic hz TOPIC [--count N]
//   snakectl diagnostics [--once]          -> /diagnostics, as `ros2 topic echo /diagnostics`
//   snakectl bag play FILE.mcap [--rate R] [--topics T...] [--clock]   (as ros2 bag play)
//   snakectl security create_keystore DIR | create_enclave DIR /ENCLAVE [--policy F|--read-only|--allow-all]
//   snakectl security create_permission DIR /ENCLAVE POLICY | generate_policy POLICY  (as ros2 security)
// Options: --timeout SECONDS (5), --namespace NS (/snake) for relative node and topic names,
// --rmw fastrtps|cyclonedds: the service wire format to call with (service.hpp).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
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

#include "bag_play.hpp"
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
#include "security_keystore.hpp"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/runtime/component_main.hpp"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/service.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_msgs/msg/BodyStatePubSubTypes.h"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/GaitCommandPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"
#include "snake_msgs/msg/ModuleCommandArrayPubSubTypes.h"
#include "snake_msgs/msg/ModuleFeedbackArrayPubSubTypes.h"
#include "teleop_keyboard.hpp"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
using namespace snake_dc::runtime;
using Clock = std::chrono::steady_clock;

namespace {

struct Options {
  std::vector<std::string> words;
  double timeout = 5.0;
  std::string ns = "/snake";
  bool once = false;
  bool types = false;
  int count = 0;  // hz: reports before exiting (0: until Ctrl-C)
  ServiceFormat format = ServiceFormat::kFastrtps;
};

struct AnySubscription {
  virtual ~AnySubscription() = default;
};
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

std::atomic<bool> g_interrupted{false};

class Ctl {
 public:
  explicit Ctl(Options options)
      : options_(std::move(options)),
        participant_("snakectl", ParticipantOptions{domain_id_from_environment(), false, &discovery_}),
        discovery_info_(participant_, kRosDiscoveryInfoTopic, QosProfile{true, true, 100},
                        [this](const rmw_dds_common::msg::ParticipantEntitiesInfo& info, const fdds::SampleInfo&) {
                          discovery_.on_discovery_info(info);
                        }) {}
  snake_dc::snakectl::ServiceTarget services() { return {participant_, timeout(), options_.format}; }

  std::chrono::milliseconds timeout() const {
    return std::chrono::milliseconds(static_cast<long>(options_.timeout * 1000));
  }
  std::string node_name(const std::string& node) const {
    return node.front() == '/' ? node : node_fqn(options_.ns, node);
  }
  std::string topic_name(const std::string& topic) const {
    return topic.front() == '/' ? topic : resolve_name(options_.ns, "snakectl", topic);
  }

  int not_found(const std::string& node) {
    std::cerr << "Node not found: " << node << " (its lifecycle services did not answer within " << options_.timeout
              << " s)\n";
    return 1;
  }

  int lifecycle_get(const std::string& node) {
    ServiceClient<lifecycle_msgs::srv::GetState_RequestPubSubType, lifecycle_msgs::srv::GetState_ResponsePubSubType>
        client(participant_, node + "/get_state", options_.format);
    if (!client.wait_for_service(timeout())) return not_found(node);
    auto reply = client.call({}, timeout());
    if (!reply) return not_found(node);
    std::cout << reply->current_state().label() << " [" << int(reply->current_state().id()) << "]\n";
    return 0;
  }

  std::optional<lifecycle_msgs::srv::GetAvailableTransitions_Response> transitions(const std::string& node) {
    ServiceClient<lifecycle_msgs::srv::GetAvailableTransitions_RequestPubSubType,
                  lifecycle_msgs::srv::GetAvailableTransitions_ResponsePubSubType>
        client(participant_, node + "/get_available_transitions", options_.format);
    if (!client.wait_for_service(timeout())) return std::nullopt;
    return client.call({}, timeout());
  }

  int lifecycle_list(const std::string& node) {
    auto reply = transitions(node);
    if (!reply) return not_found(node);
    for (const auto& t : reply->available_transitions())
      std::cout << "- " << t.transition().label() << " [" << int(t.transition().id())
                << "]\n\tStart: " << t.start_state().label() << "\n\tGoal: " << t.goal_state().label() << "\n";
    return 0;
  }

  int lifecycle_set(const std::string& node, const std::string& requested) {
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
    ServiceClient<lifecycle_msgs::srv::ChangeState_RequestPubSubType,
                  lifecycle_msgs::srv::ChangeState_ResponsePubSubType>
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

  void spin_discovery() { std::this_thread::sleep_for(std::min(timeout(), std::chrono::milliseconds(1500))); }

  // The nodes ros_discovery_info announces, as `ros2 node list` lists them.
  int node_list(bool lifecycle_only) {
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
  int node_info(const std::string& fqn) {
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

  int topic_list() {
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
  std::unique_ptr<AnySubscription> subscribe(const std::string& topic,
                                             std::function<void(const std::string&)> on_sample, int& error) {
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

  int topic_echo(const std::string& topic) {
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
    while (!done && !g_interrupted) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return 0;
  }

  int topic_hz(const std::string& topic) {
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
    while (!g_interrupted && (options_.count == 0 || reports < options_.count)) {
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
  int generate_policy(const std::string& file) {
    std::map<std::string, std::vector<snake_dc::security::ObservedNode>> graph, seen;
    auto key = [](const auto& g) { return snake_dc::security::policy_xml(g); };
    auto stable_since = Clock::now();
    const auto deadline = Clock::now() + std::max(timeout(), std::chrono::milliseconds(30000));
    while (Clock::now() < deadline && Clock::now() - stable_since < std::chrono::seconds(3) && !g_interrupted) {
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

  int run() {
    const auto& w = options_.words;
    if (w.size() == 3 && w[0] == "security" && w[1] == "generate_policy") return generate_policy(w[2]);
    if (w.size() >= 2 && w[0] == "lifecycle") {
      if (w[1] == "nodes" && w.size() == 2) return node_list(true);
      if (w.size() >= 3) {
        const std::string node = node_name(w[2]);
        if (w[1] == "get" && w.size() == 3) return lifecycle_get(node);
        if (w[1] == "list" && w.size() == 3) return lifecycle_list(node);
        if (w[1] == "set" && w.size() == 4) return lifecycle_set(node, w[3]);
      }
    } else if (w.size() == 2 && w[0] == "node" && w[1] == "list") {
      return node_list(false);
    } else if (w.size() == 3 && w[0] == "node" && w[1] == "info") {
      return node_info(node_name(w[2]));
    } else if (w.size() >= 3 && w[0] == "param") {
      namespace sc = snake_dc::snakectl;
      const std::string node = node_name(w[2]);
      if (w[1] == "list" && w.size() == 3) return sc::param_list(services(), node);
      if (w[1] == "dump" && w.size() == 3) return sc::param_dump(services(), node);
      if (w[1] == "get" && w.size() == 4) return sc::param_get(services(), node, w[3]);
      if (w[1] == "describe" && w.size() == 4) return sc::param_describe(services(), node, w[3]);
      if (w[1] == "set" && w.size() == 5) return sc::param_set(services(), node, w[3], w[4]);
    } else if (w.size() >= 2 && w[0] == "topic") {
      if (w[1] == "list" && w.size() == 2) return topic_list();
      if (w[1] == "echo" && w.size() == 3) return topic_echo(topic_name(w[2]));
      if (w[1] == "hz" && w.size() == 3) return topic_hz(topic_name(w[2]));
    }
    // The command line's subcommands allow nothing else; a new one must be handled above.
    std::cerr << "snakectl: unhandled command (see --help)\n";
    return kUsageExitCode;
  }

 private:
  Options options_;
  snake_dc::tools::GraphDiscovery discovery_;
  DdsParticipant participant_;
  Subscription<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType> discovery_info_;
};

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App app("The operator's command line for snake_dc nodes over DDS, modelled on the ros2 CLI.", "snakectl");
  app.fallthrough();  // --timeout and --namespace also after the subcommand, as ros2 takes them
  app.require_subcommand(1);
  app.add_option("--timeout", options.timeout, "Seconds to wait for discovery and replies")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--namespace", options.ns, "Namespace of relative node and topic names")->capture_default_str();
  app.add_option("--rmw", options.format, "Service wire format to call with: fastrtps or cyclonedds")
      ->transform(CLI::CheckedTransformer(std::map<std::string, ServiceFormat>{
          {"fastrtps", ServiceFormat::kFastrtps}, {"cyclonedds", ServiceFormat::kCyclonedds}}))
      ->default_str("fastrtps");
  std::string node, transition, topic, parameter, value;
  auto leaf = [&](CLI::App* parent, const std::string& name, const std::string& help, std::vector<std::string> words) {
    CLI::App* sub = parent->add_subcommand(name, help);
    sub->callback([&options, words] { options.words = words; });
    return sub;
  };
  CLI::App* lifecycle = app.add_subcommand("lifecycle", "Lifecycle nodes: state, transitions")->require_subcommand(1);
  CLI::App* get = leaf(lifecycle, "get", "Print the node's state (\"inactive [2]\")", {"lifecycle", "get"});
  get->add_option("node", node, "Node name (relative to --namespace, or /absolute)")->required();
  CLI::App* set = leaf(lifecycle, "set", "Request a transition (\"Transitioning successful\")", {"lifecycle", "set"});
  set->add_option("node", node, "Node name")->required();
  set->add_option("transition", transition, "Transition label or id (configure, activate, 3, ...)")->required();
  CLI::App* list = leaf(lifecycle, "list", "List the transitions available now", {"lifecycle", "list"});
  list->add_option("node", node, "Node name")->required();
  leaf(lifecycle, "nodes", "List the nodes that have lifecycle services", {"lifecycle", "nodes"});
  CLI::App* node_cmd = app.add_subcommand("node", "Nodes")->require_subcommand(1);
  leaf(node_cmd, "list", "List the nodes in ros_discovery_info", {"node", "list"});
  leaf(node_cmd, "info", "A node's publishers, subscribers and services", {"node", "info"})
      ->add_option("node", node, "Node name")
      ->required();
  CLI::App* param = app.add_subcommand("param", "A node's parameters (rcl_interfaces services)")->require_subcommand(1);
  leaf(param, "list", "List the node's parameters", {"param", "list"})
      ->add_option("node", node, "Node name")
      ->required();
  leaf(param, "dump", "Print the node's parameters as a ROS 2 parameter file", {"param", "dump"})
      ->add_option("node", node, "Node name")
      ->required();
  for (const auto& [verb, help] : {std::pair{"get", "Print a parameter's value"},
                                   std::pair{"describe", "Print a parameter's type, description and constraints"},
                                   std::pair{"set", "Set a parameter (YAML value: 0.5, 3, true, nc, [1.0, 2.0])"}}) {
    CLI::App* sub = leaf(param, verb, help, {"param", verb});
    sub->add_option("node", node, "Node name")->required();
    sub->add_option("parameter", parameter, "Parameter name, e.g. lateral.amplitude")->required();
    if (std::string(verb) == "set") sub->add_option("value", value, "The new value")->required();
  }
  CLI::App* topic_cmd = app.add_subcommand("topic", "Topics")->require_subcommand(1);
  CLI::App* topic_list = leaf(topic_cmd, "list", "List the topics seen", {"topic", "list"});
  topic_list->add_flag("-t,--show-types", options.types, "Show each topic's type");
  CLI::App* echo = leaf(topic_cmd, "echo", "Print the messages of a topic as YAML", {"topic", "echo"});
  echo->add_option("topic", topic, "Topic name")->required();
  echo->add_flag("--once", options.once, "Exit after the first message");
  CLI::App* hz = leaf(topic_cmd, "hz", "Print a topic's rate", {"topic", "hz"});
  hz->add_option("topic", topic, "Topic name")->required();
  hz->add_option("--count", options.count, "Reports before exiting (0: until Ctrl-C)")->check(CLI::NonNegativeNumber);
  leaf(&app, "diagnostics", "Print /diagnostics (every node's status) as `ros2 topic echo /diagnostics`",
       {"topic", "echo", "/diagnostics"})
      ->add_flag("--once", options.once, "Exit after the first message");
  CLI::App* bag_cmd = app.add_subcommand("bag", "Recordings (MCAP)")->require_subcommand(1);
  snake_dc::snakectl::PlayOptions play;
  std::string bag_file;
  CLI::App* play_cmd = leaf(bag_cmd, "play", "Republish a recording over DDS", {"bag", "play"});
  play_cmd->add_option("file", bag_file, "The .mcap file (a run folder's run.mcap)")
      ->required()
      ->check(CLI::ExistingFile);
  play_cmd->add_option("-r,--rate", play.rate, "Playback speed")->capture_default_str()->check(CLI::PositiveNumber);
  play_cmd->add_option("--topics", play.topics, "Only these topics")->allow_extra_args(false);
  play_cmd->add_flag("--clock", play.clock, "Publish /clock from the recording's time");
  play_cmd->add_option("--delay", play.delay_s, "Seconds to wait before playing (discovery)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  CLI::App* security = app.add_subcommand("security", "DDS Security keystores (SROS2 layout)")->require_subcommand(1);
  int security_exit = -1;  // set by the security subcommands' callbacks
  snake_dc::snakectl::add_security_commands(*security, options.ns, security_exit);
  std::string policy_file;
  leaf(security, "generate_policy", "Write the SROS2 policy the running graph needs (ros2 security generate_policy)",
       {"security", "generate_policy"})
      ->add_option("policy", policy_file, "Policy file to write")
      ->required();
  snake_dc::snakectl::TeleopOptions teleop;
  CLI::App* teleop_cmd =
      leaf(&app, "teleop", "Drive the snake from the keyboard (teleop_twist_keyboard's keys) on cmd_vel", {"teleop"});
  teleop_cmd->add_option("--speed", teleop.speed, "Linear speed, m/s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  teleop_cmd->add_option("--turn", teleop.turn, "Turn rate, rad/s")->capture_default_str()->check(CLI::PositiveNumber);
  teleop_cmd->add_option("--rate", teleop.rate, "Twists per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  teleop_cmd->add_option("--script", teleop.script, "Publish a steps file instead (teleop/figure_eight.yaml)");
  if (auto code = parse_command_line(app, argc, argv)) return *code;
  if (!options.words.empty() && options.words[0] == "teleop") {
    teleop.ns = options.ns;
    return snake_dc::snakectl::run_teleop(teleop);
  }
  if (!options.words.empty() && options.words[0] == "bag") return snake_dc::snakectl::play_bag(bag_file, play);
  if (security_exit >= 0) return security_exit;
  if (!policy_file.empty()) options.words.push_back(policy_file);
  if (!node.empty()) options.words.push_back(node);
  if (!transition.empty()) options.words.push_back(transition);
  if (!topic.empty()) options.words.push_back(topic);
  if (!parameter.empty()) options.words.push_back(parameter);
  if (!value.empty()) options.words.push_back(value);
  std::signal(SIGINT, [](int) { g_interrupted = true; });
  std::signal(SIGTERM, [](int) { g_interrupted = true; });
  try {
    return Ctl(options).run();
  } catch (const std::exception& e) {
    std::cerr << "snakectl: " << e.what() << "\n";
    return 1;
  }
}
