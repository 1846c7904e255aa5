#pragma once
/// What a run's summary takes from its launch file rather than from the recorded messages: the
/// controller's strategy and thresholds.

#include "snake_dc/launch/launch_spec.hpp"
#include "snake_dc/launch/run_summary.hpp"

namespace snake_dc::launch {

/// Sets summary.strategy, absition_frame and the lateral/dorsal thresholds from the controller
/// node's parameter files and overrides (they were valid: the node configured with them). A
/// problem is printed and the defaults kept.
void summarize_controller(const LaunchSpec& spec, RunSummary& summary);

}  // namespace snake_dc::launch
