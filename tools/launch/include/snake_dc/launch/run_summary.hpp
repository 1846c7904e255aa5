#pragma once
/// The summary of one snake_launch run (summary.json in the run folder), written through
/// nlohmann-json: keys in the order below, numbers to 6 significant digits, NaN as null.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace snake_dc::launch {

/// What happened to one node during the run.
struct NodeRecord {
  std::string name;
  int faults = 0;         ///< entered error processing while running
  int respawns = 0;       ///< its process started again
  int reactivations = 0;  ///< driven back to active after a fault
};

/// One topic of a recording: its ROS type and the messages recorded.
struct RecordedTopic {
  std::string type;
  std::uint64_t messages = 0;
};

/// The launch's Traverse goal (LaunchSpec::traverse), as the controller answered it.
struct TraverseRecord {
  std::string status;  ///< "succeeded", "aborted", "canceled", or "not accepted" / "running"
  int outcome = 0;     ///< Traverse_Result OUTCOME_* (0: no result)
  std::string message;
  double distance_made_good = 0;  ///< m
  double distance_remaining = 0;  ///< m
  double distance_travelled = 0;  ///< m
  double elapsed = 0;             ///< s of controller time
  std::uint64_t feedback = 0;     ///< feedback messages (rows of traverse.csv)
};

struct RunSummary {
  std::string name;                                             ///< the launch's name
  std::string strategy;                                         ///< the controller's strategy ("ds", "pdc", ...)
  double sim_time_s = 0.0;                                      ///< s of sim time recorded
  double wall_time_s = 0.0;                                     ///< s of wall time
  std::array<double, 2> displacement_xy_m{0.0, 0.0};            ///< centre of mass, start to end (m)
  double path_length_m = 0.0;                                   ///< length of the centre-of-mass path (m)
  std::string absition_frame;                                   ///< "window" or "region"
  int mode_switches = 0;                                        ///< mode changes of windows or regions
  int dc_episodes = 0;                                          ///< entries from NC into PDC or NDC
  std::map<std::string, double> window_seconds_in_mode;         ///< "lateral.NC" -> window-seconds
  std::array<double, 2> lateral_thresholds{0.0, 0.0};           ///< lower, upper (rad·s)
  std::array<double, 2> dorsal_thresholds{0.0, 0.0};            ///< lower, upper (rad·s)
  std::vector<std::pair<std::string, std::uint64_t>> rejected;  ///< counter name -> count, in order
  std::uint64_t ground_truth_samples = 0;
  bool interrupted = false;                ///< stopped by a signal before the end
  std::vector<NodeRecord> nodes;           ///< in launch order
  std::optional<TraverseRecord> traverse;  ///< when the launch sent a goal
  /// The run folder's files (name -> the topics it records, empty for files that are not a
  /// recording of topics), so the folder describes itself.
  std::map<std::string, std::map<std::string, RecordedTopic>> files;

  double displacement_m() const;     ///< |displacement_xy_m| (m)
  double real_time_factor() const;   ///< sim time / wall time (0 without wall time)
  double mean_velocity_m_s() const;  ///< displacement / sim time (0 without sim time)
};

/// The summary as JSON text (pretty-printed, newline-terminated).
std::string run_summary_json(const RunSummary& summary);

/// Writes run_summary_json to `path`; throws std::runtime_error naming the path on failure.
void write_run_summary(const std::string& path, const RunSummary& summary);

}  // namespace snake_dc::launch
