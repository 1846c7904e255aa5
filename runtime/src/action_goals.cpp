#include "snake_dc/runtime/action_goals.hpp"

#include <algorithm>
#include <cstdio>

namespace snake_dc::runtime {

const char* to_string(GoalStatus status) {
  switch (status) {
    case GoalStatus::kUnknown:
      return "unknown";
    case GoalStatus::kAccepted:
      return "accepted";
    case GoalStatus::kExecuting:
      return "executing";
    case GoalStatus::kCanceling:
      return "canceling";
    case GoalStatus::kSucceeded:
      return "succeeded";
    case GoalStatus::kCanceled:
      return "canceled";
    case GoalStatus::kAborted:
      return "aborted";
  }
  return "unknown";
}

bool is_terminal(GoalStatus status) {
  return status == GoalStatus::kSucceeded || status == GoalStatus::kCanceled || status == GoalStatus::kAborted;
}

const char* to_string(GoalEvent event) {
  switch (event) {
    case GoalEvent::kExecute:
      return "execute";
    case GoalEvent::kCancelGoal:
      return "cancel_goal";
    case GoalEvent::kSucceed:
      return "succeed";
    case GoalEvent::kAbort:
      return "abort";
    case GoalEvent::kCanceled:
      return "canceled";
  }
  return "?";
}

std::optional<GoalStatus> goal_transition(GoalStatus status, GoalEvent event) {
  // rcl_action's _goal_state_transition_map; every other pair is refused.
  switch (status) {
    case GoalStatus::kAccepted:
      if (event == GoalEvent::kExecute) return GoalStatus::kExecuting;
      if (event == GoalEvent::kCancelGoal) return GoalStatus::kCanceling;
      return std::nullopt;
    case GoalStatus::kExecuting:
      if (event == GoalEvent::kCancelGoal) return GoalStatus::kCanceling;
      if (event == GoalEvent::kSucceed) return GoalStatus::kSucceeded;
      if (event == GoalEvent::kAbort) return GoalStatus::kAborted;
      return std::nullopt;
    case GoalStatus::kCanceling:
      if (event == GoalEvent::kSucceed) return GoalStatus::kSucceeded;
      if (event == GoalEvent::kAbort) return GoalStatus::kAborted;
      if (event == GoalEvent::kCanceled) return GoalStatus::kCanceled;
      return std::nullopt;
    default:
      return std::nullopt;
  }
}

std::string to_string(const GoalId& id) {
  std::string out;
  char hex[3];
  for (const auto byte : id) {
    std::snprintf(hex, sizeof hex, "%02x", byte);
    out += hex;
  }
  return out;
}

bool ActionGoals::accept(const GoalId& id, std::int64_t now_ns) {
  Goal goal;
  goal.id = id;
  goal.accepted_ns = now_ns;
  return goals_.emplace(id, goal).second;
}

bool ActionGoals::apply(const GoalId& id, GoalEvent event, std::int64_t now_ns) {
  const auto it = goals_.find(id);
  if (it == goals_.end()) return false;
  const auto next = goal_transition(it->second.status, event);
  if (!next) return false;
  it->second.status = *next;
  if (is_terminal(*next)) it->second.finished_ns = now_ns;
  return true;
}

GoalStatus ActionGoals::status(const GoalId& id) const {
  const auto it = goals_.find(id);
  return it == goals_.end() ? GoalStatus::kUnknown : it->second.status;
}

ActionGoals::CancelSelection ActionGoals::select_for_cancel(const GoalId& id, std::int64_t stamp_ns) const {
  static const GoalId kZero{};
  CancelSelection out;
  const bool by_id = id != kZero;
  if (!by_id && stamp_ns == 0) {
    for (const auto& g : goals())
      if (!is_terminal(g.status)) out.goals.push_back(g);
    return out;
  }
  if (by_id) {
    const auto it = goals_.find(id);
    if (it == goals_.end()) {
      out.error = CancelError::kUnknownGoalId;
    } else if (is_terminal(it->second.status)) {
      out.error = CancelError::kGoalTerminated;
    } else {
      out.goals.push_back(it->second);
    }
  }
  if (stamp_ns != 0) {
    for (const auto& g : goals())
      if (g.id != id && g.accepted_ns <= stamp_ns && !is_terminal(g.status)) out.goals.push_back(g);
  }
  if (!out.goals.empty()) out.error = CancelError::kNone;
  return out;
}

std::vector<ActionGoals::Goal> ActionGoals::goals() const {
  std::vector<Goal> out;
  out.reserve(goals_.size());
  for (const auto& [id, g] : goals_) out.push_back(g);
  std::stable_sort(out.begin(), out.end(), [](const Goal& a, const Goal& b) { return a.accepted_ns < b.accepted_ns; });
  return out;
}

std::vector<GoalId> ActionGoals::expire(std::int64_t now_ns) {
  std::vector<GoalId> out;
  for (auto it = goals_.begin(); it != goals_.end();) {
    if (is_terminal(it->second.status) && now_ns - it->second.finished_ns > result_timeout_) {
      out.push_back(it->first);
      it = goals_.erase(it);
    } else {
      ++it;
    }
  }
  return out;
}

}  // namespace snake_dc::runtime
