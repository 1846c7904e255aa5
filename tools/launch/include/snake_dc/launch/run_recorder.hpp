#pragma once
/// What snake_launch records of a run, from the messages the components publish: the CSV files
/// (joint_states, joint_commands, controller_state per window, regions, ground_truth, and
/// obstacles: the simulator's latched field, one row per marker: x,y,radius,z (pegs), x,y,
/// sx,sy,yaw,z,sz (rocks' boxes; yaw of the marker's orientation)), whose
/// columns follow the messages (module_count joints, module_count + 1 links: the header is written
/// with the first message), and the counts the run summary reports (mode switches, DC episodes,
/// window-seconds per mode, path length). No DDS: snake_launch's subscriptions call it; thread
/// safe (one mutex).

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <string>

#include "sensor_msgs/msg/JointState.h"
#include "snake_dc/launch/run_summary.hpp"
#include "snake_msgs/msg/BodyState.h"
#include "snake_msgs/msg/ControllerState.h"
#include "snake_msgs/msg/HalDiagnostics.h"
#include "snake_msgs/msg/JointCommand.h"
#include "visualization_msgs/msg/MarkerArray.h"

namespace snake_dc::launch {

class RunRecorder {
 public:
  /// Opens the CSV files in `run_dir`; ground truth after `duration_s` of sim time (> 0) is not
  /// part of the run. Throws std::runtime_error naming a file that cannot be written.
  RunRecorder(const std::string& run_dir, double duration_s);

  void on_joint_states(const sensor_msgs::msg::JointState& m);
  void on_joint_commands(const snake_msgs::msg::JointCommand& m);
  void on_controller_state(const snake_msgs::msg::ControllerState& m);
  void on_ground_truth(const snake_msgs::msg::BodyState& m);
  void on_hal_diagnostics(const snake_msgs::msg::HalDiagnostics& m);
  /// Rewrites obstacles.csv from the field (the latest one received wins).
  void on_obstacles(const visualization_msgs::msg::MarkerArray& m);

  /// A one-line status: sim time, displacement, the modes of the windows on the body.
  struct Progress {
    double sim_time_s = 0.0, displacement_m = 0.0;
    std::string modes;  ///< " L[NC NC PDC]"
  };
  Progress progress() const;
  /// Flushes and closes the files; fills the summary's recorded part (time, displacement, path,
  /// mode counts, rejected counters, samples). Further messages are ignored.
  void finish(RunSummary& summary);

 private:
  void count_mode(std::map<std::uint32_t, std::uint8_t>& last, std::uint32_t key, std::uint8_t mode, bool counts);

  mutable std::mutex mutex_;
  double duration_s_;
  std::filesystem::path obstacles_path_;
  bool finished_ = false;
  std::ofstream joint_states_, joint_commands_, controller_state_, regions_, ground_truth_;
  bool joint_states_header_ = false, joint_commands_header_ = false, ground_truth_header_ = false;
  double sim_time_ = 0.0;
  bool have_start_ = false;
  Eigen::Vector3d start_ = Eigen::Vector3d::Zero(), last_ = Eigen::Vector3d::Zero();
  double path_length_ = 0.0;
  double last_controller_time_ = -1.0;
  std::map<std::string, double> mode_seconds_;              // "lateral.NC" -> window-seconds
  std::map<std::uint32_t, std::uint8_t> last_window_mode_;  // per window (window frame)
  std::map<std::uint32_t, std::uint8_t> last_region_mode_;  // per region (region frame)
  int mode_switches_ = 0;
  int dc_episodes_ = 0;  // entries from NC into PDC or NDC
  std::string modes_now_;
  std::uint32_t rejected_states_ = 0;
  snake_msgs::msg::HalDiagnostics hal_;
  bool have_hal_ = false;
  std::uint64_t samples_ = 0;
};

}  // namespace snake_dc::launch
