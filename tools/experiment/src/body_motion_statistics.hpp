#pragma once
// What a trial records of the body's motion (closed_loop_trial.cpp).

#include <algorithm>
#include <cmath>
#include <vector>

#include "snake_dc/experiment/closed_loop_trial.hpp"
#include "snake_dc/geometry/body_attitude.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

namespace snake_dc::experiment {

/// Roll, lift and self-contact of the body, sampled once per control period.
class BodyMotionStatistics {
 public:
  void update(const sim::SnakeSimulator& simulator, double dt, TrialResult& out) {
    const bool touching = simulator.self_contact_count() > 0;
    if (touching) out.self_contact_time += dt;
    if (touching && !touching_) ++out.body.self_contact_episodes;
    touching_ = touching;
    if (simulator.planar()) return;
    const sim::BodyTruth truth = simulator.body();
    const std::vector<double> clearance = simulator.link_clearances();
    bool lifted = false;
    double twist_step = 0;
    const bool have_twist = twist_.size() == truth.link_orientations.size();
    twist_.resize(truth.link_orientations.size());
    for (std::size_t i = 0; i < truth.link_orientations.size(); ++i) {
      const double roll = geometry::link_roll(truth.link_orientations[i]);
      out.body.roll_peak = std::max(out.body.roll_peak, std::abs(roll));
      roll_sum_ += std::abs(roll) * dt;
      weight_ += dt;
      lifted |= clearance[i] > kLiftHeight;
      const double twist = geometry::link_twist(truth.link_orientations[i]);
      if (have_twist) twist_step += geometry::angle_step(twist_[i], twist);
      twist_[i] = twist;
    }
    out.body.roll_travel += twist_step / static_cast<double>(std::max<std::size_t>(1, twist_.size()));
    const double heading = geometry::body_heading(truth.link_positions);
    if (have_heading_) out.body.heading_change += geometry::angle_step(heading_, heading);
    heading_ = heading;
    have_heading_ = true;
    if (lifted) out.body.lift_time += dt;
  }
  void finish(TrialResult& out) const { out.body.roll_mean = weight_ > 0 ? roll_sum_ / weight_ : 0.0; }

 private:
  bool touching_ = false;
  double roll_sum_ = 0, weight_ = 0;
  std::vector<double> twist_;  // each link's last twist, rad
  double heading_ = 0;
  bool have_heading_ = false;
};

}  // namespace snake_dc::experiment
