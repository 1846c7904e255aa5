#pragma once
/// The executable around one or more components:
///   <exe> [--params FILE]... [--namespace NS] [--name NAME] [--autostart] [-p key:=value]...
///         [--print-parameters]
/// --autostart configures and activates (exit code 1 with the error if either fails).
/// SIGINT/SIGTERM: orderly shutdown through the lifecycle, exit code 0.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "snake_dc/runtime/lifecycle_node.hpp"

namespace snake_dc::runtime {

/// Parsed command line of a component executable.
struct ComponentArguments {
  LifecycleNode::Options options;
  bool autostart = false;
  bool print_parameters = false;
};

/// Parses the arguments above; throws std::invalid_argument naming the bad argument.
ComponentArguments parse_component_arguments(int argc, char** argv, const std::string& default_name);

/// Blocks SIGINT and SIGTERM in this thread and every thread created after (call first in main).
void block_termination_signals();
/// Waits until SIGINT or SIGTERM; returns the signal number.
int wait_for_termination_signal();

/// Builds a component from its options.
using ComponentFactory = std::function<std::unique_ptr<LifecycleNode>(LifecycleNode::Options)>;

/// main() of a component executable: parse, construct, optionally autostart, wait for a signal,
/// shut down. Returns the process exit code.
int run_component(int argc, char** argv, const std::string& default_name, ComponentFactory factory);

/// Human-readable table of a component's declared parameters (--print-parameters).
std::string describe_parameters(const ParameterDeclarations& declarations);

}  // namespace snake_dc::runtime
