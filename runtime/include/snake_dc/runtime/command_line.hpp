#pragma once
/// One command-line convention for every snake_dc executable (CLI11):
/// `--help`/`-h` prints the usage with every option and exits 0; a bad command line prints
/// "<exe>: <what is wrong>", the usage line and "Run with --help for more information." and exits 2.
/// Component executables also take the ROS 2 forms (`--ros-args -p k:=v --params-file F
/// -r __ns:=/x -r __node:=name --log-level warn`), alongside the short forms.

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace snake_dc::runtime {

/// The exit code for a command line that cannot be used (as the ROS 2 tools and getopt use).
constexpr int kUsageExitCode = 2;

/// Parses argv into `app`. Returns nullopt to go on, or the exit code to return from main
/// (0 after --help, kUsageExitCode after an error, whose message is printed to stderr).
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv);

/// The usage line of `app` ("usage: snake_launch [OPTIONS] LAUNCH_FILE").
std::string usage_line(const CLI::App& app);

/// What the ROS 2 node arguments of a command line say.
struct RosArguments {
  std::vector<std::string> param_files;  ///< --params-file FILE, in order
  std::vector<std::string> overrides;    ///< -p key:=value, in order
  std::vector<std::string> remaps;       ///< -r from:=to (only __ns and __node are known)
  std::string log_level;                 ///< --log-level debug|info|warn|error ("" if not given)
  bool ros_args = false;                 ///< --ros-args was given (it changes nothing here)
};

/// Adds the ROS 2 node options to `app`, writing into `out` (which must outlive the parse).
void add_ros_arguments(CLI::App& app, RosArguments& out);

/// Applies the remaps: `__ns:=/x` sets `ns`, `__node:=n` (or `__name:=n`) sets `name`. Throws
/// std::invalid_argument naming the remap for any other (topic remapping is not supported).
void apply_remaps(const std::vector<std::string>& remaps, std::string& ns, std::string& name);

}  // namespace snake_dc::runtime
