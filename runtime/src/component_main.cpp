#include "snake_dc/runtime/component_main.hpp"

#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/runtime/logging.hpp"

namespace snake_dc::runtime {

std::optional<int> parse_component_arguments(int argc, char** argv, ComponentArguments& args) {
  const std::string exe = std::filesystem::path(argc > 0 ? argv[0] : "component").filename().string();
  CLI::App app("snake_dc lifecycle component '" + args.options.name +
                   "' (ROS 2 lifecycle over Fast DDS; --print-parameters lists its parameters)",
               exe);
  RosArguments ros;
  add_ros_arguments(app, ros);
  app.add_option("-n,--namespace", args.options.ns, "Node namespace (as -r __ns:=)")->capture_default_str();
  app.add_option("--name", args.options.name, "Node name (as -r __node:=)")->capture_default_str();
  app.add_flag("--autostart", args.autostart, "Configure and activate at start");
  app.add_flag("--print-parameters", args.print_parameters,
               "Print the declared parameters with types, defaults and ranges, and exit");
  if (auto code = parse_command_line(app, argc, argv)) return code;
  try {
    apply_remaps(ros.remaps, args.options.ns, args.options.name);
  } catch (const std::invalid_argument& e) {
    std::cerr << exe << ": " << e.what() << "\n" << usage_line(app) << "\n";
    return kUsageExitCode;
  }
  args.options.param_files = ros.param_files;
  args.options.overrides = ros.overrides;
  if (!ros.log_level.empty()) set_log_level(*log_level_from_string(ros.log_level));
  return std::nullopt;
}

void block_termination_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

int wait_for_termination_signal() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  int signal_number = 0;
  sigwait(&set, &signal_number);
  return signal_number;
}

std::string describe_parameters(const ParameterDeclarations& declarations) {
  std::ostringstream out;
  for (const auto& [name, d] : declarations.all()) {
    out << name << " (" << to_string(d.type) << ")";
    if (d.default_value)
      out << " = " << to_string(*d.default_value);
    else
      out << " [required]";
    if (d.min || d.max)
      out << "  range [" << (d.min ? std::to_string(*d.min) : "-inf") << ", "
          << (d.max ? std::to_string(*d.max) : "inf") << "]";
    if (!d.choices.empty()) {
      out << "  one of {";
      for (std::size_t i = 0; i < d.choices.size(); ++i) out << (i ? ", " : "") << d.choices[i];
      out << "}";
    }
    out << "\n    " << d.description << "\n";
  }
  return out.str();
}

int run_component(int argc, char** argv, const std::string& default_name, ComponentFactory factory) {
  block_termination_signals();
  ComponentArguments args;
  args.options.name = default_name;
  if (auto code = parse_component_arguments(argc, argv, args)) return *code;
  std::unique_ptr<LifecycleNode> node;
  try {
    node = factory(args.options);
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 1;
  }
  if (args.print_parameters) {
    std::cout << describe_parameters(node->declarations());
    return 0;
  }
  node->log_info("started, state " + label(node->state()));
  if (args.autostart) {
    for (Transition t : {Transition::kConfigure, Transition::kActivate}) {
      const auto result = node->trigger(t);
      if (!result.accepted || result.callback_return != CallbackReturn::kSuccess) {
        std::cerr << node->fqn() << ": " << label(t) << " failed: " << node->last_error() << "\n";
        node->stop();
        return 1;
      }
    }
    node->log_info("autostart: active");
  }
  const int signal_number = wait_for_termination_signal();
  node->log_info(std::string("received ") + (signal_number == SIGINT ? "SIGINT" : "SIGTERM") + ", shutting down");
  node->stop();
  node.reset();
  return 0;
}

}  // namespace snake_dc::runtime
