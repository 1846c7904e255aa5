#include "snake_dc/controller/traverse_server.hpp"

#include <cmath>

namespace snake_dc::controller {

using runtime::GoalId;
using runtime::GoalStatus;
namespace Outcomes = snake_msgs::action::Traverse_Result_Constants;

namespace {

PlanarPose planar(const BodyPose& p) { return PlanarPose{p.time, p.position.head<2>(), p.heading, p.distance}; }

std::string describe(const TraverseRequest& r) {
  char text[160];
  std::snprintf(text, sizeof text, "target (%.3f, %.3f) m %s, tolerance %.3f m, timeout %.1f s", r.target.x(),
                r.target.y(), r.relative ? "in base_link" : "in odom", r.tolerance, r.timeout);
  return text;
}

}  // namespace

TraverseServer::TraverseServer(runtime::DdsParticipant& participant, const std::string& ros_action,
                               const TraverseParams& params, const TeleopParams& teleop, double feedback_period,
                               Hooks hooks)
    : params_(params), teleop_(teleop), feedback_period_(feedback_period), hooks_(std::move(hooks)) {
  runtime::ActionServer<TraverseAction>::Callbacks callbacks;
  callbacks.goal = [this](const GoalId& id, const TraverseAction::Goal& goal) {
    const TraverseRequest r{{goal.target().x(), goal.target().y()}, goal.relative(), goal.tolerance(), goal.timeout()};
    std::string why = traverse_request_error(r);
    if (why.empty()) why = hooks_.why_not_ready();
    if (!why.empty()) {
      hooks_.log("traverse goal " + runtime::to_string(id) + " refused: " + why);
      std::lock_guard<std::mutex> lock(mutex_);
      ++refused_;
    }
    return why;
  };
  callbacks.accepted = [this](const GoalId& id, const TraverseAction::Goal& goal) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (running_) finish(*running_, Outcomes::OUTCOME_PREEMPTED, "preempted by goal " + runtime::to_string(id));
    running_.emplace();
    running_->id = id;
    running_->request = {{goal.target().x(), goal.target().y()}, goal.relative(), goal.tolerance(), goal.timeout()};
    ++accepted_;
    server_->execute(id);
    hooks_.log("traverse goal " + runtime::to_string(id) + " accepted: " + describe(running_->request));
  };
  callbacks.cancel = [this](const GoalId& id) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!running_ || running_->id != id) return false;  // finished meanwhile
    running_->cancel_requested = true;
    return true;
  };
  server_ = std::make_unique<runtime::ActionServer<TraverseAction>>(participant, ros_action, std::move(callbacks),
                                                                    hooks_.now_ns);
}

std::optional<TeleopCommand> TraverseServer::step(const std::optional<BodyPose>& pose,
                                                  const std::vector<std::uint8_t>& lateral_modes,
                                                  const std::vector<std::uint8_t>& dorsal_modes) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!running_) return std::nullopt;
  TraverseRun& r = *running_;
  if (r.cancel_requested) {
    finish(r, Outcomes::OUTCOME_CANCELED, "canceled by the client");
    return TeleopCommand{};
  }
  if (!pose) {
    finish(r, Outcomes::OUTCOME_STOPPED, "the odometry stopped");
    return TeleopCommand{};
  }
  if (!r.goal) r.goal = std::make_unique<TraverseGoal>(r.request, params_, teleop_, planar(*pose));
  r.last = r.goal->update(planar(*pose));
  if (pose->time - r.last_feedback >= feedback_period_ || r.last.outcome != TraverseOutcome::kRunning) {
    TraverseAction::Feedback f;
    f.distance_remaining(r.last.distance_remaining);
    f.progress(r.last.progress);
    f.heading_error(r.last.heading_error);
    f.distance_travelled(r.last.distance_travelled);
    f.elapsed(r.last.elapsed);
    f.lateral_modes(lateral_modes);
    f.dorsal_modes(dorsal_modes);
    f.jammed(r.last.jammed);
    f.jammed_time(r.last.jammed_time);
    server_->publish_feedback(r.id, f);
    r.last_feedback = pose->time;
  }
  switch (r.last.outcome) {
    case TraverseOutcome::kRunning:
      return r.last.command;
    case TraverseOutcome::kReached:
      finish(r, Outcomes::OUTCOME_REACHED, "reached");
      break;
    case TraverseOutcome::kJammed:
      finish(r, Outcomes::OUTCOME_JAMMED,
             r.last.no_progress
                 ? "jammed: gained less than " + std::to_string(params_.progress_distance) +
                       " m toward the target in " + std::to_string(params_.progress_window) + " s"
                 : "jammed: moved less than " + std::to_string(params_.jam_distance) + " m per " +
                       std::to_string(params_.jam_window) + " s for " + std::to_string(params_.jam_abort) + " s");
      break;
    case TraverseOutcome::kTimedOut:
      finish(r, Outcomes::OUTCOME_TIMED_OUT, "timed out");
      break;
  }
  return TeleopCommand{};
}

std::string TraverseServer::submit(const TraverseRequest& request) {
  GoalId id{};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    // "goal_pose" and a count: unique in this server, reproducible in a lockstep run.
    const std::uint64_t n = ++submitted_;
    const char tag[] = "goal_pose";
    std::copy(tag, tag + sizeof tag - 1, id.begin());
    for (int k = 0; k < 7; ++k) id[static_cast<std::size_t>(9 + k)] = static_cast<std::uint8_t>(n >> (8 * k));
  }
  TraverseAction::Goal goal;
  goal.target().x(request.target.x());
  goal.target().y(request.target.y());
  goal.relative(request.relative);
  goal.tolerance(request.tolerance);
  goal.timeout(request.timeout);
  return server_->submit(id, goal);  // its callbacks take mutex_
}

void TraverseServer::stop(const std::string& why) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (running_) finish(*running_, Outcomes::OUTCOME_STOPPED, why);
}

void TraverseServer::finish(TraverseRun& r, std::uint8_t outcome, const std::string& message) {
  TraverseAction::Result result;
  result.outcome(outcome);
  if (r.goal) {
    result.distance_made_good(r.goal->start_distance() - r.last.distance_remaining);
    result.distance_remaining(r.last.distance_remaining);
    result.distance_travelled(r.last.distance_travelled);
    result.elapsed(r.last.elapsed);
  } else {
    result.distance_remaining(std::nan(""));  // never stepped: nothing measured
  }
  result.message(message);
  const GoalStatus status = outcome == Outcomes::OUTCOME_REACHED    ? GoalStatus::kSucceeded
                            : outcome == Outcomes::OUTCOME_CANCELED ? GoalStatus::kCanceled
                                                                    : GoalStatus::kAborted;
  server_->finish(r.id, status, result);
  char text[200];
  std::snprintf(text, sizeof text, " (made good %.3f m of %.3f m, travelled %.3f m, %.1f s)",
                result.distance_made_good(), r.goal ? r.goal->start_distance() : 0.0, result.distance_travelled(),
                result.elapsed());
  hooks_.log("traverse goal " + runtime::to_string(r.id) + " " + runtime::to_string(status) + ": " + message + text);
  running_.reset();
}

bool TraverseServer::running() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return running_.has_value();
}
std::uint64_t TraverseServer::accepted() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return accepted_;
}
std::uint64_t TraverseServer::refused() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return refused_;
}

}  // namespace snake_dc::controller
