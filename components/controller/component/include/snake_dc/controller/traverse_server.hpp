#pragma once
/// The controller's Traverse action (snake_msgs/action/Traverse): a planner's goal "crawl to this
/// point of the odom frame", run by controller::TraverseGoal on the odometry, through the teleop.
///   action      traverse  (<ns>/traverse/_action/{send_goal,cancel_goal,get_result} services,
///                          .../{feedback,status} topics: runtime/action_server.hpp)
///   accepts     while the controller is active and its odometry runs, a request with a finite
///               target, tolerance > 0 and timeout >= 0; a newer goal preempts the running one
///               (which ends ABORTED, outcome PREEMPTED): one goal runs at a time, as in nav2
///   feedback    every feedback_period s of stamp time: distance remaining, progress, heading
///               error, distance travelled, the modes per body region, jam state
///   results     REACHED (SUCCEEDED); CANCELED (CANCELED, at the next control step after the
///               request); JAMMED, TIMED_OUT, PREEMPTED, STOPPED (ABORTED)
/// Threads: step() and stop() run under the controller's lock; the action server's callbacks on
/// DDS listener threads take this class's lock (order: controller -> this -> action server).

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "snake_dc/controller/body_odometry.hpp"
#include "snake_dc/controller/traverse_goal.hpp"
#include "snake_dc/interfaces/traverse_action.hpp"
#include "snake_dc/runtime/action_server.hpp"

namespace snake_dc::controller {

using interfaces::TraverseAction;

/// The goal a TraverseServer runs (at namespace scope: std::optional of a nested class with default
/// member initializers is not constructible inside the enclosing class for clang).
struct TraverseRun {
  runtime::GoalId id{};
  TraverseRequest request;
  std::unique_ptr<TraverseGoal> goal;  // from the first pose after acceptance
  bool cancel_requested = false;
  double last_feedback = -1e300;
  TraverseGoal::Step last;
};

class TraverseServer {
 public:
  struct Hooks {
    std::function<std::string()> why_not_ready;   ///< "" when a goal may start (takes the controller's lock)
    std::function<std::int64_t()> now_ns;         ///< the node's clock
    std::function<void(const std::string&)> log;  ///< one line per goal event
  };
  TraverseServer(runtime::DdsParticipant& participant, const std::string& ros_action, const TraverseParams& params,
                 const TeleopParams& teleop, double feedback_period, Hooks hooks);

  /// One control step at the odometry pose `pose` with the regions' modes (head to tail):
  /// the teleop command of the running goal, or nullopt when none runs.
  std::optional<TeleopCommand> step(const std::optional<BodyPose>& pose, const std::vector<std::uint8_t>& lateral_modes,
                                    const std::vector<std::uint8_t>& dorsal_modes);
  /// A goal from inside the process (goal_pose), run as a client's: the same checks, preempting
  /// the running goal, on the action's status topic under its own goal id. "" when accepted.
  std::string submit(const TraverseRequest& request);
  /// Ends the running goal (ABORTED, outcome STOPPED): the controller left active.
  void stop(const std::string& why);
  /// Whether a goal is running (accepted, not yet finished).
  bool running() const;
  /// Goals accepted, and refused, since construction.
  std::uint64_t accepted() const;
  std::uint64_t refused() const;

 private:
  void finish(TraverseRun& r, std::uint8_t outcome, const std::string& message);  // holds mutex_

  TraverseParams params_;
  TeleopParams teleop_;
  double feedback_period_;
  Hooks hooks_;
  mutable std::mutex mutex_;
  std::optional<TraverseRun> running_;
  std::uint64_t accepted_ = 0, refused_ = 0;
  std::uint64_t submitted_ = 0;                                    // goals of submit(): their ids count up
  std::unique_ptr<runtime::ActionServer<TraverseAction>> server_;  // last: its callbacks use the above
};

}  // namespace snake_dc::controller
