#pragma once
/// The executable around one or more components (CLI11, the convention of command_line.hpp):
///   <exe> [--ros-args] [--params-file FILE]... [-p key:=value]... [-r __ns:=/x] [-r __node:=n]
///         [--log-level L] [--namespace NS] [--name NAME] [--autostart] [--print-parameters]
/// --autostart configures and activates (exit code 1 with the error if either fails).
/// SIGINT/SIGTERM: orderly shutdown through the lifecycle, exit code 0.

#include <functional>
#include <memory>
#include <optional>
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

/// Parses the arguments above into `args` (whose options.name is the default name). Returns
/// nullopt to go on, or the exit code (0 after --help; 2, with the error on stderr, for a bad line).
std::optional<int> parse_component_arguments(int argc, char** argv, ComponentArguments& args);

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
