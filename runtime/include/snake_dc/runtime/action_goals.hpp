#pragma once
/// The goals of one ROS 2 action server and the protocol's rules for them, apart from DDS (the
/// ActionServer in action_server.hpp puts them on the wire): rcl_action's goal state machine,
/// its selection of the goals a cancel request names, and the retention of finished goals for
/// result_timeout (rcl_action's default: 15 min) so that a late get_result still finds them.

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace snake_dc::runtime {

/// unique_identifier_msgs/UUID: the goal's id, chosen by the client.
using GoalId = std::array<std::uint8_t, 16>;

/// action_msgs/GoalStatus STATUS_*.
enum class GoalStatus : std::int8_t {
  kUnknown = 0,
  kAccepted = 1,
  kExecuting = 2,
  kCanceling = 3,
  kSucceeded = 4,
  kCanceled = 5,
  kAborted = 6,
};
/// "unknown", "accepted", ... (as ros2 action prints them, lower case).
const char* to_string(GoalStatus status);
/// Succeeded, canceled or aborted: a result exists.
bool is_terminal(GoalStatus status);

/// rcl_action's goal events.
enum class GoalEvent { kExecute, kCancelGoal, kSucceed, kAbort, kCanceled };
const char* to_string(GoalEvent event);
/// The state `event` leads to from `status`, or nullopt where rcl_action refuses it
/// (rcl_action_transition_goal_state: e.g. kSucceed from kAccepted).
std::optional<GoalStatus> goal_transition(GoalStatus status, GoalEvent event);

/// "1a2b...": 32 hex digits, as ros2 action prints a goal id.
std::string to_string(const GoalId& id);
/// action_msgs/CancelGoal's ERROR_*.
enum class CancelError : std::int8_t { kNone = 0, kRejected = 1, kUnknownGoalId = 2, kGoalTerminated = 3 };

class ActionGoals {
 public:
  /// `result_timeout`: ns a finished goal is kept (status and result) after it finished.
  explicit ActionGoals(std::int64_t result_timeout_ns = 900'000'000'000) : result_timeout_(result_timeout_ns) {}

  struct Goal {
    GoalId id{};
    std::int64_t accepted_ns = 0;  ///< the server's clock at acceptance (GoalInfo.stamp)
    GoalStatus status = GoalStatus::kAccepted;
    std::int64_t finished_ns = 0;  ///< when it reached a terminal state
  };

  /// Adds a goal in kAccepted; false when the id is already known.
  bool accept(const GoalId& id, std::int64_t now_ns);
  /// Applies `event` to goal `id`; false when the goal is unknown or the machine refuses the event.
  bool apply(const GoalId& id, GoalEvent event, std::int64_t now_ns);
  /// The goal's status; kUnknown when not known (never accepted, or expired).
  GoalStatus status(const GoalId& id) const;

  /// The goals a cancel request {goal id, stamp} names, by rcl_action_process_cancel_request's
  /// rules (zero id and zero stamp: every goal; zero id: those accepted at or before the stamp;
  /// an id: that goal, and with a stamp also those before it), only those not yet terminal; and
  /// the error when there are none: kUnknownGoalId (the id is not known), kGoalTerminated (it has
  /// finished), else kNone with an empty list.
  struct CancelSelection {
    std::vector<Goal> goals;
    CancelError error = CancelError::kNone;
  };
  CancelSelection select_for_cancel(const GoalId& id, std::int64_t stamp_ns) const;

  /// Every goal known, oldest accepted first (the status topic's list).
  std::vector<Goal> goals() const;
  /// Forgets goals finished more than result_timeout ago; returns them.
  std::vector<GoalId> expire(std::int64_t now_ns);

 private:
  std::int64_t result_timeout_;
  std::map<GoalId, Goal> goals_;
};

}  // namespace snake_dc::runtime
