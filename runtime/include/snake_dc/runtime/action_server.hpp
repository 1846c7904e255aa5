#pragma once
/// A ROS 2 action server as rclcpp_action speaks it, on the project's services and topics:
///   <action>/_action/send_goal    service  <Action>_SendGoal: {goal_id, goal} -> {accepted, stamp}
///   <action>/_action/cancel_goal  service  action_msgs/CancelGoal
///   <action>/_action/get_result   service  <Action>_GetResult: {goal_id} -> {status, result},
///                                          answered when the goal has finished
///   <action>/_action/feedback     topic    <Action>_FeedbackMessage {goal_id, feedback}
///   <action>/_action/status       topic    action_msgs/GoalStatusArray (reliable, transient local,
///                                          depth 1: rcl_action's status QoS), on every change
/// The services answer both rmw wire formats (service.hpp). The goals' rules are ActionGoals'
/// (action_goals.hpp); what to accept and how to run a goal is the owner's, through Callbacks.
///
/// Threads: the callbacks run on the DDS listener threads with no lock of this class held, so
/// they may take the owner's lock; the owner may call execute/publish_feedback/finish from any
/// thread, holding its own lock (this class never calls back while holding its own).
///
/// `Action` names the generated types: SendGoalRequestPST, SendGoalResponsePST,
/// GetResultRequestPST, GetResultResponsePST, FeedbackMessagePST (fastddsgen PubSubTypes), and
/// Goal, Result, Feedback.

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "action_msgs/msg/GoalStatusArrayPubSubTypes.h"
#include "action_msgs/srv/CancelGoalPubSubTypes.h"
#include "snake_dc/runtime/action_goals.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/service.hpp"

namespace snake_dc::runtime {

/// builtin_interfaces/Time <-> ns.
inline builtin_interfaces::msg::Time action_stamp(std::int64_t ns) {
  builtin_interfaces::msg::Time t;
  t.sec(static_cast<std::int32_t>(ns / 1'000'000'000));
  t.nanosec(static_cast<std::uint32_t>(ns % 1'000'000'000));
  return t;
}
inline std::int64_t action_stamp_ns(const builtin_interfaces::msg::Time& t) {
  return static_cast<std::int64_t>(t.sec()) * 1'000'000'000 + t.nanosec();
}

template <class Action>
class ActionServer {
 public:
  using Goal = typename Action::Goal;
  using Result = typename Action::Result;
  using Feedback = typename Action::Feedback;

  struct Callbacks {
    /// Accept this goal? Returns "" to accept, else why not (logged by the caller, the client
    /// sees accepted = false). The goal is not yet known to the server.
    std::function<std::string(const GoalId&, const Goal&)> goal;
    /// The goal was accepted (status ACCEPTED, the client has its answer): start it (execute()).
    std::function<void(const GoalId&, const Goal&)> accepted;
    /// A client asks to cancel this goal: true to take the request (status CANCELING; the owner
    /// then finishes it with kCanceled, or otherwise), false to refuse.
    std::function<bool(const GoalId&)> cancel;
  };

  /// `now_ns`: the server's clock (the owner's: sim time under use_sim_time).
  ActionServer(DdsParticipant& participant, const std::string& ros_action, Callbacks callbacks,
               std::function<std::int64_t()> now_ns, std::int64_t result_timeout_ns = 900'000'000'000)
      : callbacks_(std::move(callbacks)),
        now_ns_(std::move(now_ns)),
        goals_(result_timeout_ns),
        status_(participant, topic_to_dds(ros_action + "/_action/status"), QosProfile::latched()),
        feedback_(participant, topic_to_dds(ros_action + "/_action/feedback"), QosProfile::reliable_default()),
        send_goal_(participant, ros_action + "/_action/send_goal",
                   [this](const auto& request, const RequestId& id) { on_send_goal(request, id); }),
        cancel_goal_(participant, ros_action + "/_action/cancel_goal",
                     [this](const auto& request, const RequestId& id) { on_cancel_goal(request, id); }),
        get_result_(participant, ros_action + "/_action/get_result",
                    [this](const auto& request, const RequestId& id) { on_get_result(request, id); }) {
    publish_status();
  }

  /// ACCEPTED -> EXECUTING; false when the goal is not in ACCEPTED.
  bool execute(const GoalId& id) { return apply(id, GoalEvent::kExecute); }

  /// Publishes feedback for a goal that is executing or canceling; false otherwise.
  bool publish_feedback(const GoalId& id, const Feedback& feedback) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto s = goals_.status(id);
      if (s != GoalStatus::kExecuting && s != GoalStatus::kCanceling) return false;
    }
    typename Action::FeedbackMessagePST::type message;
    message.goal_id().uuid(id);
    message.feedback(feedback);
    return feedback_.publish(message);
  }

  /// Ends a goal: kSucceeded, kAborted or kCanceled, with its result; answers every get_result
  /// waiting for it. False when the goal's state does not allow it (rcl_action's machine).
  bool finish(const GoalId& id, GoalStatus terminal, const Result& result) {
    const GoalEvent event = terminal == GoalStatus::kSucceeded  ? GoalEvent::kSucceed
                            : terminal == GoalStatus::kCanceled ? GoalEvent::kCanceled
                                                                : GoalEvent::kAbort;
    std::vector<RequestId> waiting;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!goals_.apply(id, event, now_ns_())) return false;
      results_[id] = result;
      const auto it = waiting_.find(id);
      if (it != waiting_.end()) {
        waiting = std::move(it->second);
        waiting_.erase(it);
      }
    }
    typename Action::GetResultResponsePST::type response;
    response.status(static_cast<std::int8_t>(terminal));
    response.result(result);
    for (const auto& request : waiting) get_result_.reply(request, response);
    publish_status();
    return true;
  }

  GoalStatus status(const GoalId& id) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return goals_.status(id);
  }
  /// A goal from inside the process, taken as a client's would be (nav2's goal_pose: its navigator
  /// sends itself a NavigateToPose goal): the same checks, status and callbacks, no reply to send.
  /// "" when accepted, else why not.
  std::string submit(const GoalId& id, const Goal& goal) {
    const std::string why = admit(id, goal, now_ns_());
    if (why.empty()) {
      publish_status();
      callbacks_.accepted(id, goal);
    }
    return why;
  }

  /// Requests that could not be read, per service (send_goal + cancel_goal + get_result).
  std::uint64_t malformed_requests() const {
    return send_goal_.malformed_requests() + cancel_goal_.malformed_requests() + get_result_.malformed_requests();
  }

 private:
  bool apply(const GoalId& id, GoalEvent event) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!goals_.apply(id, event, now_ns_())) return false;
    }
    publish_status();
    return true;
  }

  /// The owner's check, then the goal into the table (ACCEPTED); why not, or "".
  std::string admit(const GoalId& id, const Goal& goal, std::int64_t now) {
    std::string why;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (goals_.status(id) != GoalStatus::kUnknown) why = "goal id " + to_string(id) + " is already known";
    }
    if (why.empty()) why = callbacks_.goal(id, goal);
    if (!why.empty()) return why;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!goals_.accept(id, now)) why = "goal id " + to_string(id) + " could not be accepted";
    goals_.expire(now);
    for (auto it = results_.begin(); it != results_.end();)  // drop results of expired goals
      it = goals_.status(it->first) == GoalStatus::kUnknown ? results_.erase(it) : std::next(it);
    return why;
  }

  void on_send_goal(const typename Action::SendGoalRequestPST::type& request, const RequestId& rid) {
    const GoalId id = request.goal_id().uuid();
    const std::int64_t now = now_ns_();
    typename Action::SendGoalResponsePST::type response;
    response.accepted(admit(id, request.goal(), now).empty());
    response.stamp(action_stamp(now));
    send_goal_.reply(rid, response);
    if (!response.accepted()) return;
    publish_status();
    callbacks_.accepted(id, request.goal());
  }

  void on_cancel_goal(const action_msgs::srv::CancelGoal_Request& request, const RequestId& rid) {
    ActionGoals::CancelSelection selection;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      selection =
          goals_.select_for_cancel(request.goal_info().goal_id().uuid(), action_stamp_ns(request.goal_info().stamp()));
    }
    action_msgs::srv::CancelGoal_Response response;
    bool any = false;
    for (const auto& g : selection.goals) {
      if (!callbacks_.cancel(g.id)) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      if (!goals_.apply(g.id, GoalEvent::kCancelGoal, now_ns_())) continue;  // finished meanwhile
      action_msgs::msg::GoalInfo info;
      info.goal_id().uuid(g.id);
      info.stamp(action_stamp(g.accepted_ns));
      response.goals_canceling().push_back(info);
      any = true;
    }
    // rclcpp_action: goals named but every one refused -> ERROR_REJECTED.
    CancelError error = selection.error;
    if (!selection.goals.empty() && !any) error = CancelError::kRejected;
    response.return_code(static_cast<std::int8_t>(error));
    cancel_goal_.reply(rid, response);
    if (any) publish_status();
  }

  void on_get_result(const typename Action::GetResultRequestPST::type& request, const RequestId& rid) {
    const GoalId id = request.goal_id().uuid();
    typename Action::GetResultResponsePST::type response;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const GoalStatus s = goals_.status(id);
      if (s != GoalStatus::kUnknown && !is_terminal(s)) {
        waiting_[id].push_back(rid);  // answered by finish()
        return;
      }
      response.status(static_cast<std::int8_t>(s));
      if (const auto it = results_.find(id); it != results_.end()) response.result(it->second);
    }
    get_result_.reply(rid, response);
  }

  void publish_status() {
    std::lock_guard<std::mutex> order(status_mutex_);  // snapshots are written in the order taken
    action_msgs::msg::GoalStatusArray array;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& g : goals_.goals()) {
        action_msgs::msg::GoalStatus s;
        s.goal_info().goal_id().uuid(g.id);
        s.goal_info().stamp(action_stamp(g.accepted_ns));
        s.status(static_cast<std::int8_t>(g.status));
        array.status_list().push_back(s);
      }
    }
    status_.publish(array);
  }

  Callbacks callbacks_;
  std::function<std::int64_t()> now_ns_;
  mutable std::mutex mutex_;  // goals_, results_, waiting_
  ActionGoals goals_;
  std::map<GoalId, Result> results_;
  std::map<GoalId, std::vector<RequestId>> waiting_;
  std::mutex status_mutex_;  // taken before mutex_: one status snapshot and write at a time
  Publisher<action_msgs::msg::GoalStatusArrayPubSubType> status_;
  Publisher<typename Action::FeedbackMessagePST> feedback_;
  ServiceServer<typename Action::SendGoalRequestPST, typename Action::SendGoalResponsePST> send_goal_;
  ServiceServer<action_msgs::srv::CancelGoal_RequestPubSubType, action_msgs::srv::CancelGoal_ResponsePubSubType>
      cancel_goal_;
  ServiceServer<typename Action::GetResultRequestPST, typename Action::GetResultResponsePST> get_result_;
};

}  // namespace snake_dc::runtime
