#include "snake_dc/runtime/component_main.hpp"

#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace snake_dc::runtime {

ComponentArguments parse_component_arguments(int argc, char** argv, const std::string& default_name) {
  ComponentArguments args;
  args.options.name = default_name;
  auto value = [&](int& i, const std::string& flag) -> std::string {
    if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
    return argv[++i];
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--params" || a == "--params-file") {
      args.options.param_files.push_back(value(i, a));
    } else if (a == "--namespace" || a == "-n") {
      args.options.ns = value(i, a);
    } else if (a == "--name") {
      args.options.name = value(i, a);
    } else if (a == "--autostart") {
      args.autostart = true;
    } else if (a == "-p") {
      args.options.overrides.push_back(value(i, a));
    } else if (a == "--print-parameters") {
      args.print_parameters = true;
    } else if (a == "--ros-args") {
      // accepted for familiarity; the flags above work with or without it
    } else {
      throw std::invalid_argument("unknown argument '" + a +
                                  "' (expected --params FILE, --namespace NS, --name NAME, "
                                  "--autostart, -p key:=value, --print-parameters)");
    }
  }
  return args;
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
    if (d.default_value) out << " = " << to_string(*d.default_value);
    else out << " [required]";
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
  try {
    args = parse_component_arguments(argc, argv, default_name);
  } catch (const std::exception& e) {
    std::cerr << argv[0] << ": " << e.what() << "\n";
    return 2;
  }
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
  node->log_info(std::string("received ") + (signal_number == SIGINT ? "SIGINT" : "SIGTERM") +
                 ", shutting down");
  node->stop();
  node.reset();
  return 0;
}

}  // namespace snake_dc::runtime
