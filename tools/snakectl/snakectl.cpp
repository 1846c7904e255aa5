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
//   snakectl action send_goal ACTION TYPE GOAL [--feedback]  (as ros2 action send_goal; Ctrl-C cancels)
//   snakectl bag play FILE.mcap [--rate R] [--topics T...] [--clock]   (as ros2 bag play)
//   snakectl security create_keystore DIR | create_enclave DIR /ENCLAVE [--policy F|--read-only|--allow-all]
//   snakectl security create_permission DIR /ENCLAVE POLICY | generate_policy POLICY  (as ros2 security)
//   snakectl hebi lookup [--timeout S]     -> the HEBI modules found (family, name, MAC)
// Options: --timeout SECONDS (5), --namespace NS (/snake) for relative node and topic names,
// --rmw fastrtps|cyclonedds: the service wire format to call with (service.hpp).
#include <csignal>
#include <functional>
#include <iostream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "action_commands.hpp"
#include "bag_play.hpp"
#include "graph_commands.hpp"
#include "hebi_commands.hpp"
#include "param_commands.hpp"
#include "security_keystore.hpp"
#include "snake_dc/runtime/command_line.hpp"
#include "teleop_keyboard.hpp"

using namespace snake_dc::snakectl;
using snake_dc::runtime::ServiceFormat;

namespace {

/// What the command line asks for: one of the actions, with the arguments its callbacks read.
struct Invocation {
  GraphOptions graph;
  std::string node, transition, topic, parameter, value, policy_file, bag_file;
  std::string action, action_type, goal;
  bool feedback = false;
  double result_timeout = 0.0;
  PlayOptions play;
  TeleopOptions teleop;
  int security_exit = -1;                       ///< set by the security subcommands' callbacks
  std::function<int()> standalone;              ///< teleop, bag play: no graph participant
  std::function<int(GraphCommands&)> on_graph;  ///< the rest
};

/// The subcommand tree, each leaf setting its action.
void add_commands(CLI::App& app, Invocation& in) {
  app.fallthrough();  // --timeout and --namespace also after the subcommand, as ros2 takes them
  app.require_subcommand(1);
  app.add_option("--timeout", in.graph.timeout, "Seconds to wait for discovery and replies")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--namespace", in.graph.ns, "Namespace of relative node and topic names")->capture_default_str();
  app.add_option("--rmw", in.graph.format, "Service wire format to call with: fastrtps or cyclonedds")
      ->transform(CLI::CheckedTransformer(std::map<std::string, ServiceFormat>{
          {"fastrtps", ServiceFormat::kFastrtps}, {"cyclonedds", ServiceFormat::kCyclonedds}}))
      ->default_str("fastrtps");
  auto leaf = [&in](CLI::App* parent, const std::string& name, const std::string& help,
                    std::function<int(GraphCommands&)> action) {
    CLI::App* sub = parent->add_subcommand(name, help);
    sub->callback([&in, action] { in.on_graph = action; });
    return sub;
  };
  auto node = [&in](GraphCommands& g) { return g.node_name(in.node); };
  CLI::App* lifecycle = app.add_subcommand("lifecycle", "Lifecycle nodes: state, transitions")->require_subcommand(1);
  leaf(lifecycle, "get", "Print the node's state (\"inactive [2]\")",
       [node](GraphCommands& g) { return g.lifecycle_get(node(g)); })
      ->add_option("node", in.node, "Node name (relative to --namespace, or /absolute)")
      ->required();
  CLI::App* set = leaf(lifecycle, "set", "Request a transition (\"Transitioning successful\")",
                       [node, &in](GraphCommands& g) { return g.lifecycle_set(node(g), in.transition); });
  set->add_option("node", in.node, "Node name")->required();
  set->add_option("transition", in.transition, "Transition label or id (configure, activate, 3, ...)")->required();
  leaf(lifecycle, "list", "List the transitions available now",
       [node](GraphCommands& g) { return g.lifecycle_list(node(g)); })
      ->add_option("node", in.node, "Node name")
      ->required();
  leaf(lifecycle, "nodes", "List the nodes that have lifecycle services",
       [](GraphCommands& g) { return g.node_list(true); });
  CLI::App* node_cmd = app.add_subcommand("node", "Nodes")->require_subcommand(1);
  leaf(node_cmd, "list", "List the nodes in ros_discovery_info", [](GraphCommands& g) { return g.node_list(false); });
  leaf(node_cmd, "info", "A node's publishers, subscribers and services",
       [node](GraphCommands& g) { return g.node_info(node(g)); })
      ->add_option("node", in.node, "Node name")
      ->required();
  CLI::App* param = app.add_subcommand("param", "A node's parameters (rcl_interfaces services)")->require_subcommand(1);
  leaf(param, "list", "List the node's parameters",
       [node](GraphCommands& g) { return param_list(g.services(), node(g)); })
      ->add_option("node", in.node, "Node name")
      ->required();
  leaf(param, "dump", "Print the node's parameters as a ROS 2 parameter file",
       [node](GraphCommands& g) { return param_dump(g.services(), node(g)); })
      ->add_option("node", in.node, "Node name")
      ->required();
  struct NamedParameterVerb {
    const char* verb;
    const char* help;
    std::function<int(GraphCommands&)> action;
  };
  const NamedParameterVerb named[] = {
      {"get", "Print a parameter's value",
       [node, &in](GraphCommands& g) { return param_get(g.services(), node(g), in.parameter); }},
      {"describe", "Print a parameter's type, description and constraints",
       [node, &in](GraphCommands& g) { return param_describe(g.services(), node(g), in.parameter); }},
      {"set", "Set a parameter (YAML value: 0.5, 3, true, nc, [1.0, 2.0])",
       [node, &in](GraphCommands& g) { return param_set(g.services(), node(g), in.parameter, in.value); }}};
  for (const auto& [verb, help, action] : named) {
    CLI::App* sub = leaf(param, verb, help, action);
    sub->add_option("node", in.node, "Node name")->required();
    sub->add_option("parameter", in.parameter, "Parameter name, e.g. lateral.amplitude")->required();
    if (std::string(verb) == "set") sub->add_option("value", in.value, "The new value")->required();
  }
  auto topic = [&in](GraphCommands& g) { return g.topic_name(in.topic); };
  CLI::App* topic_cmd = app.add_subcommand("topic", "Topics")->require_subcommand(1);
  leaf(topic_cmd, "list", "List the topics seen", [](GraphCommands& g) {
    return g.topic_list();
  })->add_flag("-t,--show-types", in.graph.types, "Show each topic's type");
  CLI::App* echo = leaf(topic_cmd, "echo", "Print the messages of a topic as YAML",
                        [topic](GraphCommands& g) { return g.topic_echo(topic(g)); });
  echo->add_option("topic", in.topic, "Topic name")->required();
  echo->add_flag("--once", in.graph.once, "Exit after the first message");
  CLI::App* hz =
      leaf(topic_cmd, "hz", "Print a topic's rate", [topic](GraphCommands& g) { return g.topic_hz(topic(g)); });
  hz->add_option("topic", in.topic, "Topic name")->required();
  hz->add_option("--count", in.graph.count, "Reports before exiting (0: until Ctrl-C)")->check(CLI::NonNegativeNumber);
  leaf(&app, "diagnostics", "Print /diagnostics (every node's status) as `ros2 topic echo /diagnostics`",
       [](GraphCommands& g) { return g.topic_echo(g.topic_name("/diagnostics")); })
      ->add_flag("--once", in.graph.once, "Exit after the first message");
  CLI::App* action_cmd = app.add_subcommand("action", "Actions (ROS 2 action protocol)")->require_subcommand(1);
  CLI::App* send_goal =
      leaf(action_cmd, "send_goal", "Send a goal and print its feedback and result", [&in](GraphCommands& g) {
        return action_send_goal(g.services(), g.topic_name(in.action), in.action_type, in.goal, in.feedback,
                                in.result_timeout);
      });
  send_goal->add_option("action", in.action, "Action name (traverse: the controller's, under --namespace)")->required();
  send_goal->add_option("type", in.action_type, std::string("Action type: ") + known_action_types())->required();
  send_goal->add_option("goal", in.goal, "The goal as YAML: \"{target: {x: 1.0, y: 0.5}, tolerance: 0.1}\"")
      ->required();
  send_goal->add_flag("-f,--feedback", in.feedback, "Print the feedback messages");
  send_goal->add_option("--result-timeout", in.result_timeout, "Seconds to wait for the result (0: until it comes)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  CLI::App* bag_cmd = app.add_subcommand("bag", "Recordings (MCAP)")->require_subcommand(1);
  CLI::App* play_cmd = bag_cmd->add_subcommand("play", "Republish a recording over DDS");
  play_cmd->callback([&in] { in.standalone = [&in] { return play_bag(in.bag_file, in.play); }; });
  play_cmd->add_option("file", in.bag_file, "The .mcap file (a run folder's run.mcap)")
      ->required()
      ->check(CLI::ExistingFile);
  play_cmd->add_option("-r,--rate", in.play.rate, "Playback speed")->capture_default_str()->check(CLI::PositiveNumber);
  play_cmd->add_option("--topics", in.play.topics, "Only these topics")->allow_extra_args(false);
  play_cmd->add_flag("--clock", in.play.clock, "Publish /clock from the recording's time");
  play_cmd->add_option("--delay", in.play.delay_s, "Seconds to wait before playing (discovery)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  CLI::App* security = app.add_subcommand("security", "DDS Security keystores (SROS2 layout)")->require_subcommand(1);
  add_security_commands(*security, in.graph.ns, in.security_exit);
  leaf(security, "generate_policy", "Write the SROS2 policy the running graph needs (ros2 security generate_policy)",
       [&in](GraphCommands& g) { return g.generate_policy(in.policy_file); })
      ->add_option("policy", in.policy_file, "Policy file to write")
      ->required();
  CLI::App* teleop_cmd =
      app.add_subcommand("teleop", "Drive the snake from the keyboard (teleop_twist_keyboard's keys) on cmd_vel");
  teleop_cmd->callback([&in] {
    in.standalone = [&in] {
      in.teleop.ns = in.graph.ns;
      return run_teleop(in.teleop);
    };
  });
  teleop_cmd->add_option("--speed", in.teleop.speed, "Linear speed, m/s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  teleop_cmd->add_option("--turn", in.teleop.turn, "Turn rate, rad/s")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  teleop_cmd->add_option("--rate", in.teleop.rate, "Twists per second")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1000.0));
  teleop_cmd->add_option("--script", in.teleop.script, "Publish a steps file instead (teleop/figure_eight.yaml)");
  CLI::App* hebi_cmd = app.add_subcommand("hebi", "HEBI modules (the real robot's bus)")->require_subcommand(1);
  hebi_cmd->add_subcommand("lookup", "List the HEBI modules on the network (family, name, MAC)")->callback([&in] {
    in.standalone = [&in] { return hebi_lookup_command(in.graph.timeout); };
  });
}

}  // namespace

int main(int argc, char** argv) {
  Invocation in;
  CLI::App app("The operator's command line for snake_dc nodes over DDS, modelled on the ros2 CLI.", "snakectl");
  add_commands(app, in);
  if (auto code = snake_dc::runtime::parse_command_line(app, argc, argv)) return *code;
  if (in.standalone) return in.standalone();
  if (in.security_exit >= 0) return in.security_exit;
  if (!in.on_graph) {  // the command line's subcommands allow nothing else
    std::cerr << "snakectl: unhandled command (see --help)\n";
    return snake_dc::runtime::kUsageExitCode;
  }
  std::signal(SIGINT, [](int) { graph_interrupted() = true; });
  std::signal(SIGTERM, [](int) { graph_interrupted() = true; });
  try {
    GraphCommands graph(in.graph);
    return in.on_graph(graph);
  } catch (const std::exception& e) {
    std::cerr << "snakectl: " << e.what() << "\n";
    return 1;
  }
}
