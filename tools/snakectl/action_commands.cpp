#include "action_commands.hpp"

#include <yaml-cpp/yaml.h>

#include <iostream>
#include <set>
#include <thread>

#include "graph_commands.hpp"
#include "message_printers.hpp"
#include "snake_dc/interfaces/traverse_action.hpp"
#include "snake_dc/runtime/action_client.hpp"

namespace snake_dc::snakectl {

using interfaces::TraverseAction;
using runtime::GoalStatus;

const char* known_action_types() { return "snake_msgs/action/Traverse"; }

namespace {

/// The goal's YAML as Traverse_Goal; throws std::invalid_argument naming the field.
TraverseAction::Goal parse_traverse_goal(const std::string& text) {
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument("the goal is not YAML: " + std::string(e.what()));
  }
  if (!node.IsMap())
    throw std::invalid_argument("the goal must be a YAML map, e.g. \"{target: {x: 1.0}, tolerance: 0.1}\"");
  TraverseAction::Goal goal;
  auto number = [](const YAML::Node& n, const std::string& field) {
    try {
      return n.as<double>();
    } catch (const YAML::Exception&) {
      throw std::invalid_argument("goal field '" + field + "': expected a number, got '" + YAML::Dump(n) + "'");
    }
  };
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node& value = entry.second;
    if (key == "target") {
      if (!value.IsMap()) throw std::invalid_argument("goal field 'target': expected a map {x, y, z}");
      for (const auto& axis : value) {
        const std::string a = axis.first.as<std::string>();
        const double v = number(axis.second, "target." + a);
        if (a == "x")
          goal.target().x(v);
        else if (a == "y")
          goal.target().y(v);
        else if (a == "z")
          goal.target().z(v);
        else
          throw std::invalid_argument("goal field 'target." + a + "' is not one of x, y, z");
      }
    } else if (key == "relative") {
      try {
        goal.relative(value.as<bool>());
      } catch (const YAML::Exception&) {
        throw std::invalid_argument("goal field 'relative': expected true or false");
      }
    } else if (key == "tolerance") {
      goal.tolerance(number(value, key));
    } else if (key == "timeout") {
      goal.timeout(number(value, key));
    } else {
      throw std::invalid_argument("goal field '" + key + "' is not one of target, relative, tolerance, timeout (" +
                                  std::string(known_action_types()) + ")");
    }
  }
  return goal;
}

/// ros2 action prints statuses upper case.
std::string upper(const char* s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace

int action_send_goal(const ServiceTarget& target, const std::string& action, const std::string& type,
                     const std::string& goal_text, bool feedback, double result_timeout) {
  if (type != known_action_types()) {
    std::cerr << "snakectl: unknown action type '" << type << "' (known: " << known_action_types() << ")\n";
    return 2;
  }
  TraverseAction::Goal goal;
  try {
    goal = parse_traverse_goal(goal_text);
  } catch (const std::invalid_argument& e) {
    std::cerr << "snakectl: " << e.what() << "\n";
    return 2;
  }
  std::mutex print_mutex;
  runtime::ActionClient<TraverseAction> client(target.participant, action, target.format,
                                               [&](const runtime::GoalId&, const TraverseAction::Feedback& f) {
                                                 if (!feedback) return;
                                                 std::lock_guard<std::mutex> lock(print_mutex);
                                                 std::cout << "Feedback:\n";
                                                 tools::YamlWriter w(std::cout);
                                                 print(w, f);
                                                 std::cout << "\n" << std::flush;
                                               });
  std::cout << "Waiting for an action server to become available...\n" << std::flush;
  if (!client.wait_for_server(target.timeout)) {
    std::cerr << "snakectl: no action server " << action << " answered within the timeout\n";
    return 1;
  }
  {
    std::lock_guard<std::mutex> lock(print_mutex);
    std::cout << "Sending goal:\n";
    tools::YamlWriter w(std::cout);
    print(w, goal);
    std::cout << "\n" << std::flush;
  }
  const auto response = client.send_goal(goal, target.timeout);
  if (!response) {
    std::cerr << "snakectl: the action server did not answer the goal\n";
    return 1;
  }
  if (!response->accepted) {
    std::cout << "Goal was rejected.\n";
    return 1;
  }
  std::cout << "Goal accepted with ID: " << runtime::to_string(response->id) << "\n\n" << std::flush;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(result_timeout);
  bool canceled = false;
  while (!runtime::is_terminal(client.status(response->id))) {
    if (graph_interrupted() && !canceled) {
      canceled = true;
      const auto c = client.cancel(response->id, target.timeout);
      std::cout << (c && !c->goals_canceling().empty() ? "Canceling goal...\n" : "Failed to cancel goal\n")
                << std::flush;
    }
    if (result_timeout > 0 && std::chrono::steady_clock::now() > deadline) {
      std::cerr << "snakectl: no result within " << result_timeout << " s\n";
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const auto result = client.get_result(response->id, target.timeout);
  if (!result) {
    std::cerr << "snakectl: the action server did not send the result\n";
    return 1;
  }
  std::lock_guard<std::mutex> lock(print_mutex);
  std::cout << "Result:\n";
  tools::YamlWriter w(std::cout);
  print(w, result->result);
  std::cout << "\nGoal finished with status: " << upper(runtime::to_string(result->status)) << "\n" << std::flush;
  return result->status == GoalStatus::kSucceeded ? 0 : 1;
}

}  // namespace snake_dc::snakectl
