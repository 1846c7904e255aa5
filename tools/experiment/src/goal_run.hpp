#pragma once
// A trial's Traverse goal, sent and judged as a client of the action would (closed_loop_trial.cpp).

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <random>

#include "odometry_check.hpp"
#include "snake_dc/controller/controller_setup.hpp"
#include "snake_dc/controller/traverse_goal.hpp"
#include "snake_dc/experiment/closed_loop_trial.hpp"

namespace snake_dc::experiment {

/// The trial's Traverse goal (GoalTask), as a client of the controller's Traverse action sends
/// one: the TraverseGoal on the odometry's pose (or the truth's: motion capture), whose command the
/// ControllerLoop takes as the component takes the action's; judged against the true chassis.
class GoalRun {
 public:
  GoalRun(const GoalTask& task, const controller::ControllerSetup& cs, std::uint64_t seed) : task_(task), cs_(cs) {
    std::mt19937_64 random(seed ^ 0x9e3779b97f4a7c15ull);  // its own stream: the noise draws are unchanged
    distance_ = std::uniform_real_distribution<double>(task.distance_min, task.distance_max)(random);
    bearing_ = std::uniform_real_distribution<double>(task.bearing_min, task.bearing_max)(random);
  }
  /// One control step at `time`: the goal's teleop command while it runs (nullopt before it
  /// starts and after it ended; ended() says which).
  std::optional<controller::TeleopCommand> update(double time, const OdometryCheck& odometry, TrialResult& out) {
    if (!task_.enabled || ended_ || time + 1e-9 < task_.start || !odometry.have_truth()) return std::nullopt;
    const controller::BodyPose& p = odometry.pose();
    controller::PlanarPose pose{p.time, p.position.head<2>(), p.heading, p.distance};
    if (task_.pose_source == "truth") {  // motion capture: the true chassis in the odom frame's axes
      pose.position = odometry.true_position();
      pose.heading = odometry.true_heading();
    }
    if (!goal_) start(time, odometry, pose, out);
    const controller::TraverseGoal::Step step = goal_->update(pose);
    const Eigen::Vector2d truth = odometry.true_position();
    if (time - last_path_time_ >= kPathPeriod) {  // the chassis sways with the gait: sample the path at 1 s
      out.goal.true_path += (truth - last_true_).norm();
      last_true_ = truth;
      last_path_time_ = time;
    }
    out.goal.true_remaining = (truth - true_target_).norm();
    out.goal.true_closest = std::min(out.goal.true_closest, out.goal.true_remaining);
    out.goal.odometry_remaining = step.distance_remaining;
    out.goal.time = time - start_;
    out.goal.outcome = controller::to_string(step.outcome);
    ended_ = step.outcome != controller::TraverseOutcome::kRunning;
    if (ended_) return std::nullopt;
    return step.command;
  }
  /// Whether the goal has ended (the trial ends with it).
  bool ended() const { return ended_; }
  /// At the trial's end: a goal still running has timed out (the trial's duration).
  void finish(TrialResult& out) const {
    if (out.goal.sent && !ended_) out.goal.outcome = controller::to_string(controller::TraverseOutcome::kTimedOut);
  }

 private:
  void start(double time, const OdometryCheck& odometry, const controller::PlanarPose& pose, TrialResult& out) {
    controller::TraverseRequest request;
    const double b = bearing_ * M_PI / 180.0;
    request.target = {distance_ * std::cos(b), distance_ * std::sin(b)};
    request.relative = true;
    request.tolerance = task_.tolerance;
    goal_.emplace(request, cs_.settings.traverse, cs_.settings.teleop, pose);
    const double h = odometry.true_heading();
    true_target_ = odometry.true_position() + distance_ * Eigen::Vector2d(std::cos(h + b), std::sin(h + b));
    out.goal.sent = true;
    out.goal.distance = distance_;
    out.goal.bearing = bearing_;
    out.goal.true_closest = (odometry.true_position() - true_target_).norm();
    start_ = time;
    last_true_ = odometry.true_position();
    last_path_time_ = time;
  }

  GoalTask task_;
  const controller::ControllerSetup& cs_;
  static constexpr double kPathPeriod = 1.0;  // s
  double distance_ = 0, bearing_ = 0, start_ = 0, last_path_time_ = 0;
  std::optional<controller::TraverseGoal> goal_;
  Eigen::Vector2d true_target_ = Eigen::Vector2d::Zero(), last_true_ = Eigen::Vector2d::Zero();
  bool ended_ = false;
};

}  // namespace snake_dc::experiment
