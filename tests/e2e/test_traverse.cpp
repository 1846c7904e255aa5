// A planner's goal, end to end: a launch file with a `traverse:` goal (TraverseGoalSender) on the
// realtime open ground of teleop_demo.yaml: the controller reaches it and the run folder says so
// (summary.json "traverse", traverse.csv); then `snakectl action send_goal`, as `ros2 action
// send_goal`, sends a second goal to the same controller and prints its feedback and result.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "../helpers/mcap_reader.hpp"
#include "../helpers/test_support.hpp"

using namespace snake_dc::test;
namespace fs = std::filesystem;
using std::chrono::milliseconds;

TEST(Traverse, SnakectlRefusesABadGoalNamingTheField) {
  std::string out;
  EXPECT_EQ(run_command({built("snakectl"), "--timeout", "1", "action", "send_goal", "traverse",
                         "snake_msgs/action/Traverse", "{target: {x: 1, w: 2}}"},
                        out),
            2);
  EXPECT_NE(out.find("snakectl: goal field 'target.w' is not one of x, y, z"), std::string::npos) << out;
  EXPECT_EQ(run_command({built("snakectl"), "--timeout", "1", "action", "send_goal", "traverse",
                         "snake_msgs/action/Traverse", "{tolerance: far}"},
                        out),
            2);
  EXPECT_NE(out.find("snakectl: goal field 'tolerance': expected a number, got 'far'"), std::string::npos) << out;
  EXPECT_EQ(run_command({built("snakectl"), "--timeout", "1", "action", "send_goal", "traverse",
                         "nav2_msgs/action/NavigateToPose", "{}"},
                        out),
            2);
  EXPECT_NE(out.find("unknown action type 'nav2_msgs/action/NavigateToPose' (known: snake_msgs/action/Traverse)"),
            std::string::npos)
      << out;
}

TEST(Traverse, ALaunchGoalAndASnakectlGoalAreReachedOnOpenGround) {
  const std::string ns = unique("/traverse");
  const fs::path out = fresh_dir("traverse_run");
  fs::create_directories(out);
  // teleop_demo.yaml with a goal 0.25 m ahead.
  std::string launch_text = read_text(source("config/launch/teleop_demo.yaml"));
  launch_text += "  traverse: {x: 0.25, y: 0.0, relative: true, tolerance: 0.1}\n";
  for (const char* p : {"params/sim_peg_array.yaml", "params/sim_sea_snake_actuator.yaml", "params/sim_teleop.yaml",
                        "params/hal.yaml", "params/controller.yaml", "params/controller_teleop.yaml"})
    launch_text.replace(launch_text.find(p), std::strlen(p), source(std::string("config/") + p));
  const fs::path launch_file = out / "traverse_launch.yaml";
  std::ofstream(launch_file) << launch_text;
  ChildProcess launch({built("snake_launch"), launch_file.string(), "--duration", "0", "--no-plots", "--no-video",
                       "--output", out.string(), "--namespace", ns, "-p", "hal:module_timeout:=2.0", "-p",
                       "hal:command_lifetime:=2.0"});
  ASSERT_TRUE(wait_until([&] { return launch.output().find("Traverse goal succeeded") != std::string::npos; },
                         milliseconds(120000)))
      << launch.output();
  std::string cli;
  const int code =
      run_command({built("snakectl"), "--namespace", ns, "--timeout", "10", "action", "send_goal", "traverse",
                   "snake_msgs/action/Traverse",
                   "{target: {x: 0.2, y: 0.1}, relative: true, tolerance: 0.1, timeout: 60}", "--feedback"},
                  cli);
  EXPECT_EQ(code, 0) << cli;
  for (const char* line : {"Waiting for an action server to become available...", "Sending goal:\n",
                           "Goal accepted with ID: ", "Feedback:\ndistance_remaining: ", "Result:\noutcome: 1\n",
                           "message: reached\n", "Goal finished with status: SUCCEEDED\n"})
    EXPECT_NE(cli.find(line), std::string::npos) << line << "\n" << cli;
  launch.signal(SIGTERM);
  ASSERT_EQ(launch.wait(milliseconds(30000)), 0) << launch.output();
  fs::path run;
  for (const auto& e : fs::directory_iterator(out))
    if (e.is_directory()) run = e.path();
  const std::string summary = read_text((run / "summary.json").string());
  EXPECT_NE(summary.find("\"status\": \"succeeded\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"message\": \"reached\""), std::string::npos) << summary;
  std::ifstream csv(run / "traverse.csv");
  std::string header, row;
  std::getline(csv, header);
  EXPECT_EQ(header, "elapsed,distance_remaining,progress,heading_error,distance_travelled,jammed,jammed_time");
  int rows = 0;
  while (std::getline(csv, row)) ++rows;
  EXPECT_GE(rows, 5) << "feedback every 0.1 s of the goal";
  // run.mcap holds the action's feedback too (both goals'), decoded by npm's reader with the
  // ros2msg schema of snake_msgs/action/Traverse_FeedbackMessage.
  const std::string feedback_topic = ns + "/traverse/_action/feedback";
  const auto bag = read_mcap((run / "run.mcap").string(), feedback_topic);
  ASSERT_TRUE(bag["topics"].contains(feedback_topic)) << bag["topics"].dump().substr(0, 3000);
  EXPECT_EQ(bag["topics"][feedback_topic]["schema"], "snake_msgs/action/Traverse_FeedbackMessage");
  EXPECT_GT(bag["topics"][feedback_topic]["count"].get<int>(), rows);
  const auto& first = bag["dump"][0]["message"];
  EXPECT_EQ(first["goal_id"]["uuid"].size(), 16u);
  EXPECT_GT(first["feedback"]["distance_remaining"].get<double>(), 0.0);
  fs::remove_all(out);
}
