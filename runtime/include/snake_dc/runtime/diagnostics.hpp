#pragma once
/// The ROS diagnostics convention: every node publishes diagnostic_msgs/DiagnosticArray on
/// /diagnostics once a second (wall clock), one DiagnosticStatus named after the node (its fully
/// qualified name, as diagnostic_updater's "node: task" with the node as the task), read by
/// rqt_robot_monitor, Foxglove's diagnostics panel and `ros2 topic echo /diagnostics`. The base
/// node reports its lifecycle state, last error and the malformed service requests it dropped;
/// each component adds its own counters (LifecycleNode::report_diagnostics).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace snake_dc::runtime {

/// One node's status: level, a one-line message, key/value pairs.
struct DiagnosticReport {
  enum class Level : std::uint8_t { kOk = 0, kWarn = 1, kError = 2, kStale = 3 };
  Level level = Level::kOk;
  std::string message;  ///< "" is sent as "ok"
  std::vector<std::pair<std::string, std::string>> values;

  void add(const std::string& key, const std::string& value) { values.emplace_back(key, value); }
  void add(const std::string& key, std::uint64_t value) { add(key, std::to_string(value)); }
  /// Raises the level to at least `l` and appends `why` to the message ("; " between).
  void raise(Level l, const std::string& why) {
    if (static_cast<int>(l) > static_cast<int>(level)) level = l;
    message += (message.empty() ? "" : "; ") + why;
  }
};

}  // namespace snake_dc::runtime
