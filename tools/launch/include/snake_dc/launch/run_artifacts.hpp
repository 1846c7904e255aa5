#pragma once
/// What a run's folder gets from its launch file after the run, for the summary and the plots:
/// the controller's strategy and thresholds, and the obstacle field of the simulator's world.

#include <filesystem>

#include "snake_dc/launch/launch_spec.hpp"
#include "snake_dc/launch/run_summary.hpp"

namespace snake_dc::launch {

/// Sets summary.strategy, absition_frame and the lateral/dorsal thresholds from the controller
/// node's parameter files and overrides (they were valid: the node configured with them). A
/// problem is printed and the defaults kept.
void summarize_controller(const LaunchSpec& spec, RunSummary& summary);

/// Writes `file` (x,y,radius,sx,sy,yaw,z,sz per obstacle, m and rad) for the top view: the
/// obstacles rebuilt from the simulator node's world file and seed. A problem is printed.
void write_obstacles_csv(const LaunchSpec& spec, const std::filesystem::path& file);

}  // namespace snake_dc::launch
