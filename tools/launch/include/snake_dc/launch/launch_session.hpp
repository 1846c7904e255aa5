#pragma once
/// One run of a launch file, start to end: its run folder (params/, logs/), the components
/// (processes, or threads with --single-process) and the recording, the lifecycle bring-up, the
/// supervision while it runs (respawn of a node that exits, re-activation of one that faults),
/// the orderly shutdown and the run's artifacts (CSV, summary.json, run.mcap, run.mp4, plots).
/// snake_launch is its command line; the experiment harness runs snake_launch.

#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "snake_dc/launch/launch_options.hpp"
#include "snake_dc/launch/launch_spec.hpp"

namespace snake_dc::launch {

class LaunchSession {
 public:
  /// Makes the run folder under spec.output_dir (a copy of the launch file and every parameter
  /// file in params/), prints it, starts the nodes and the recording. Throws std::runtime_error
  /// naming a node that could not start.
  LaunchSession(const ResolvedLaunch& launch, const LaunchOptions& options);
  ~LaunchSession();
  LaunchSession(const LaunchSession&) = delete;
  LaunchSession& operator=(const LaunchSession&) = delete;

  /// Brings the nodes up, runs until spec.duration of sim time (of wall time in a launch without a
  /// simulator: the real robot, HEBI's imitation group) or until `stop`, shuts down and
  /// writes the artifacts. The exit code: 0, or 1 when a node failed to come up, exited or
  /// faulted without respawn, or the summary could not be written.
  int run(const std::atomic<bool>& stop);
  /// A second Ctrl-C (or SIGTERM) while run() is ending: SIGKILL to every component now, from the
  /// signal watcher's thread; the process exits right after (130).
  void kill_all_now() const;

  /// The run folder.
  const std::filesystem::path& run_dir() const { return run_dir_; }

 private:
  struct Parts;
  /// The supervision loop from `wall_start` (when the run began, for the status line's RTF);
  /// 0 at the end of the run, 1 when a node was lost for good.
  int supervise(const std::atomic<bool>& stop, std::chrono::steady_clock::time_point wall_start);
  /// Prints each respawned node heard reaching active since, and forgets it.
  void announce_heard_respawns();
  /// summary.json, obstacles.csv, run.mp4 and the plots; the exit code given, or 1 if the
  /// summary could not be written.
  int write_artifacts(int code, bool interrupted, double wall_s);

  LaunchSpec spec_;
  std::string ns_;  ///< spec_.ns normalised
  bool simulated_;  ///< a snake_sim node runs: sim time, ground truth, the video
  LaunchOptions options_;
  std::filesystem::path run_dir_;
  std::unique_ptr<Parts> parts_;
  /// Respawned nodes not yet heard reaching active (they autostart): node index -> its
  /// transition-event count at the respawn. The run's end waits for them (transitions.csv complete).
  std::map<std::size_t, std::size_t> unheard_respawns_;
};

}  // namespace snake_dc::launch
