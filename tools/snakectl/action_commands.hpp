#pragma once
// `snakectl action send_goal ACTION TYPE GOAL [--feedback]`: a goal to an action server, its
// feedback and result printed as `ros2 action send_goal` prints them. Ctrl-C cancels the goal.

#include <string>

#include "param_commands.hpp"

namespace snake_dc::snakectl {

/// The action types snakectl can send ("snake_msgs/action/Traverse").
const char* known_action_types();

/// Sends the YAML `goal` (e.g. "{target: {x: 1.0, y: 0.5}, tolerance: 0.1}") to `action`
/// and waits for the result (forever unless `result_timeout` > 0 s). Exit code: 0 when the goal
/// succeeded, 1 otherwise (not answered, rejected, aborted, canceled), 2 for a bad goal or type.
int action_send_goal(const ServiceTarget& target, const std::string& action, const std::string& type,
                     const std::string& goal, bool feedback, double result_timeout);

}  // namespace snake_dc::snakectl
