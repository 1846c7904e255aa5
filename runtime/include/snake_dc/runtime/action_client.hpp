#pragma once
/// A ROS 2 action client (rclcpp_action's protocol, action_server.hpp): sends a goal with a
/// fresh random id, hears its feedback and status, waits for its result, cancels. In either
/// rmw's service wire format (service.hpp). Used by `snakectl action` and the tests.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <random>
#include <string>

#include "snake_dc/runtime/action_server.hpp"

namespace snake_dc::runtime {

template <class Action>
class ActionClient {
 public:
  using Goal = typename Action::Goal;
  using Result = typename Action::Result;
  using Feedback = typename Action::Feedback;
  /// Feedback of the goals this client sent, on the DDS listener thread.
  using FeedbackCallback = std::function<void(const GoalId&, const Feedback&)>;

  ActionClient(DdsParticipant& participant, const std::string& ros_action,
               ServiceFormat format = ServiceFormat::kFastrtps, FeedbackCallback feedback_callback = {})
      : on_feedback_(std::move(feedback_callback)),
        send_goal_(participant, ros_action + "/_action/send_goal", format),
        cancel_goal_(participant, ros_action + "/_action/cancel_goal", format),
        get_result_(participant, ros_action + "/_action/get_result", format),
        feedback_(participant, topic_to_dds(ros_action + "/_action/feedback"), QosProfile::reliable_default(),
                  [this](const auto& message, const auto&) { on_feedback(message); }),
        status_(participant, topic_to_dds(ros_action + "/_action/status"), QosProfile::latched(),
                [this](const auto& message, const auto&) { on_status(message); }) {}

  /// True once the three services are matched.
  bool wait_for_server(std::chrono::milliseconds timeout) {
    return send_goal_.wait_for_service(timeout) && cancel_goal_.wait_for_service(timeout) &&
           get_result_.wait_for_service(timeout);
  }

  struct GoalResponse {
    GoalId id{};
    bool accepted = false;
    std::int64_t stamp_ns = 0;
  };
  /// Sends `goal` under a new random id; nullopt when the server did not answer in time.
  std::optional<GoalResponse> send_goal(const Goal& goal, std::chrono::milliseconds timeout) {
    typename Action::SendGoalRequestPST::type request;
    GoalResponse out;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto& byte : out.id) byte = static_cast<std::uint8_t>(random_() & 0xff);
      mine_.insert(out.id);
    }
    request.goal_id().uuid(out.id);
    request.goal(goal);
    const auto response = send_goal_.call(request, timeout);
    if (!response) return std::nullopt;
    out.accepted = response->accepted();
    out.stamp_ns = action_stamp_ns(response->stamp());
    return out;
  }

  struct ResultResponse {
    GoalStatus status = GoalStatus::kUnknown;
    Result result;
  };
  /// Asks for the goal's result and waits (the server answers once the goal has finished).
  std::optional<ResultResponse> get_result(const GoalId& id, std::chrono::milliseconds timeout) {
    typename Action::GetResultRequestPST::type request;
    request.goal_id().uuid(id);
    const auto response = get_result_.call(request, timeout);
    if (!response) return std::nullopt;
    return ResultResponse{static_cast<GoalStatus>(response->status()), response->result()};
  }

  /// Cancels goal `id` (all zeros: every goal; with `stamp_ns`, also those accepted before it).
  std::optional<action_msgs::srv::CancelGoal_Response> cancel(const GoalId& id, std::chrono::milliseconds timeout,
                                                              std::int64_t stamp_ns = 0) {
    action_msgs::srv::CancelGoal_Request request;
    request.goal_info().goal_id().uuid(id);
    request.goal_info().stamp(action_stamp(stamp_ns));
    return cancel_goal_.call(request, timeout);
  }

  /// The last status the server published for `id` (kUnknown: none heard).
  GoalStatus status(const GoalId& id) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = statuses_.find(id);
    return it == statuses_.end() ? GoalStatus::kUnknown : it->second;
  }
  /// Waits until the status topic reports `status` for `id`.
  bool wait_for_status(const GoalId& id, GoalStatus status, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return cv_.wait_for(lock, timeout, [&] {
      const auto it = statuses_.find(id);
      return it != statuses_.end() && it->second == status;
    });
  }

 private:
  void on_feedback(const typename Action::FeedbackMessagePST::type& message) {
    const GoalId id = message.goal_id().uuid();
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!mine_.count(id)) return;  // another client's goal
    }
    if (on_feedback_) on_feedback_(id, message.feedback());
  }
  void on_status(const action_msgs::msg::GoalStatusArray& array) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& s : array.status_list())
      statuses_[s.goal_info().goal_id().uuid()] = static_cast<GoalStatus>(s.status());
    cv_.notify_all();
  }

  FeedbackCallback on_feedback_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::mt19937_64 random_{std::random_device{}()};
  std::set<GoalId> mine_;
  std::map<GoalId, GoalStatus> statuses_;
  ServiceClient<typename Action::SendGoalRequestPST, typename Action::SendGoalResponsePST> send_goal_;
  ServiceClient<action_msgs::srv::CancelGoal_RequestPubSubType, action_msgs::srv::CancelGoal_ResponsePubSubType>
      cancel_goal_;
  ServiceClient<typename Action::GetResultRequestPST, typename Action::GetResultResponsePST> get_result_;
  Subscription<typename Action::FeedbackMessagePST> feedback_;
  Subscription<action_msgs::msg::GoalStatusArrayPubSubType> status_;
};

}  // namespace snake_dc::runtime
