#pragma once
/// The generated types of snake_msgs/action/Traverse, named for runtime::ActionServer and
/// runtime::ActionClient (the controller's server, snakectl's and the tests' clients).

#include "snake_msgs/action/TraversePubSubTypes.h"

namespace snake_dc::interfaces {

struct TraverseAction {
  using Goal = snake_msgs::action::Traverse_Goal;
  using Result = snake_msgs::action::Traverse_Result;
  using Feedback = snake_msgs::action::Traverse_Feedback;
  using SendGoalRequestPST = snake_msgs::action::Traverse_SendGoal_RequestPubSubType;
  using SendGoalResponsePST = snake_msgs::action::Traverse_SendGoal_ResponsePubSubType;
  using GetResultRequestPST = snake_msgs::action::Traverse_GetResult_RequestPubSubType;
  using GetResultResponsePST = snake_msgs::action::Traverse_GetResult_ResponsePubSubType;
  using FeedbackMessagePST = snake_msgs::action::Traverse_FeedbackMessagePubSubType;
};

}  // namespace snake_dc::interfaces
