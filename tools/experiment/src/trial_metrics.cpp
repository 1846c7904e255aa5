#include "snake_dc/experiment/trial_metrics.hpp"

#include <cmath>

namespace snake_dc::experiment {

TrialMetrics trial_metrics(const std::vector<TrajectorySample>& trajectory, const JamCriterion& jam, double duration) {
  TrialMetrics m;
  if (trajectory.empty()) return m;
  const auto planar = [](const TrajectorySample& a, const TrajectorySample& b) {
    return std::hypot(b.x - a.x, b.y - a.y);
  };
  m.displacement = planar(trajectory.front(), trajectory.back());
  m.mean_velocity = duration > 0 ? m.displacement / duration : 0.0;
  bool jammed = false;
  std::size_t back = 0;  // oldest sample within the jam window
  for (std::size_t i = 1; i < trajectory.size(); ++i) {
    m.path_length += planar(trajectory[i - 1], trajectory[i]);
    const double t = trajectory[i].t;
    if (t - trajectory.front().t < jam.window) continue;  // no full window yet
    while (back + 1 < i && t - trajectory[back + 1].t >= jam.window) ++back;
    const bool now = planar(trajectory[back], trajectory[i]) < jam.distance;
    if (now && !jammed) ++m.jams;
    if (now) m.jammed_time += t - trajectory[i - 1].t;
    jammed = now;
  }
  return m;
}

}  // namespace snake_dc::experiment
