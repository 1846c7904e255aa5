#pragma once
/// What a trial is judged by, computed from the geometric centre's trajectory alone, so the
/// in-process and DDS paths are measured the same way.

#include <cstdint>
#include <vector>

#include "snake_dc/experiment/experiment_config.hpp"

namespace snake_dc::experiment {

/// The geometric centre at sim time t, m.
struct TrajectorySample {
  double t = 0, x = 0, y = 0, z = 0;
};

struct TrialMetrics {
  double displacement = 0;   ///< |centre(end) - centre(start)| in the ground plane, m (the paper's measure)
  double mean_velocity = 0;  ///< displacement / duration, m/s
  double path_length = 0;    ///< sum of sample-to-sample moves in the ground plane, m
  int jams = 0;              ///< entries into the jammed state (JamCriterion)
  double jammed_time = 0;    ///< s spent jammed
};

/// Metrics of a trajectory sampled at increasing times; `duration` divides the displacement.
TrialMetrics trial_metrics(const std::vector<TrajectorySample>& trajectory, const JamCriterion& jam, double duration);

}  // namespace snake_dc::experiment
