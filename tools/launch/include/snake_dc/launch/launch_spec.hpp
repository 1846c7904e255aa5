#pragma once
/// A launch file (config/launch/*.yaml): which components run, with which parameter files.
/// Read by snake_launch and by snake_experiment, which runs the same nodes in-process.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace snake_dc::launch {

/// The niceness of what watches a run without being part of its loop: the recorder's writing
/// thread and the Foxglove bridge's process (snake_launch --viewer).
inline constexpr int kObserverNice = 10;

/// One component of a launch.
struct NodeSpec {
  std::string name, executable;
  std::vector<std::string> params;     ///< resolved absolute paths, in order
  std::vector<std::string> overrides;  ///< key:=value, applied after the files
  int line = 0;                        ///< where the launch file declares it (1-based)
  bool respawn = false;                ///< a process that exits is started again (--autostart); a fault re-activates it
  double respawn_delay = 0.0;          ///< s to wait before starting it again
  int nice = 0;  ///< CPU niceness of its process (0..19): an observer (the bridge) yields the cores to the loop
};

/// A Traverse goal the launcher sends the controller once every node is active (its action,
/// snake_msgs/action/Traverse): feedback and result go to the run folder's traverse.csv and
/// summary.json.
struct TraverseGoalSpec {
  double x = 0, y = 0;      ///< m: the target (odom frame, or base_link when relative)
  bool relative = true;     ///< in base_link at acceptance: x toward the head, y left
  double tolerance = 0.15;  ///< m
  double timeout = 0.0;     ///< s of controller time (0: none)
};

struct LaunchSpec {
  std::string name = "run", ns = "/snake", output_dir = "runs";
  double duration = 120.0;  ///< s of sim time (0: until stopped)
  bool single_process = false, plots = true;
  std::vector<NodeSpec> nodes;               ///< configured in this order, activated in reverse
  std::optional<TraverseGoalSpec> traverse;  ///< sent once all are active (needs a snake_controller)

  /// The node running `executable` ("snake_sim"), or nullptr.
  const NodeSpec* node_running(const std::string& executable) const;
  /// The node called `name` ("sim"), or nullptr.
  const NodeSpec* node_named(const std::string& node_name) const;
};

/// Thrown for a bad launch file; what() names the file and the problem.
class LaunchSpecError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// "NODE:key:=value" (a command line's -p for one node of a launch) as {NODE, "key:=value"};
/// nullopt when it is not of that form (snake_launch and snake_experiment read -p the same way).
std::optional<std::pair<std::string, std::string>> split_node_override(const std::string& text);

/// Reads and validates a launch file before anything starts: known keys only, node names unique
/// and valid, executables found (find_component_executable), parameter files found (with
/// runtime::find_config_file) and well-formed. Each error names the launch file, line and key.
LaunchSpec load_launch_spec(const std::string& path);

}  // namespace snake_dc::launch
