// run.mcap of a real snake_launch run, read by an independent reader (npm's @mcap/core and
// Foxglove's ROS 2 decoder): every topic of the loop is there with its schema, the counts are
// those summary.json lists, and the joint states are the CSV recording's, every one.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "../helpers/mcap_reader.hpp"
#include "../helpers/test_support.hpp"

namespace fs = std::filesystem;
using snake_dc::test::built;
using snake_dc::test::fresh;
using snake_dc::test::fresh_dir;
using snake_dc::test::run_command;
using snake_dc::test::source;

TEST(RunRecording, RunMcapHoldsEveryTopicWithTheCsvsValues) {
  const fs::path out = fresh_dir("mcap");
  const std::string ns = "/" + fresh("mcap");
  std::string log;
  // In a DDS domain of its own (helpers/test_domain.cpp: /clock and /tf are global topics, parallel
  // tests publish them too), and one process: samples reach both recorders synchronously.
  ASSERT_EQ(run_command({built("snake_launch"), source("config/launch/peg_array_demo.yaml"), "--duration", "4",
                         "--single-process", "--no-plots", "--output", out.string(), "--namespace", ns},
                        log, std::chrono::milliseconds(120000)),
            0)
      << log;
  fs::path run;
  for (const auto& e : fs::directory_iterator(out)) run = e.path();
  ASSERT_TRUE(fs::exists(run / "run.mcap")) << log;
  std::ifstream summary_file(run / "summary.json");
  const auto summary = nlohmann::json::parse(summary_file);
  const auto& listed = summary["files"]["run.mcap"];

  const auto bag = snake_dc::test::read_mcap((run / "run.mcap").string(), ns + "/joint_states");
  EXPECT_EQ(bag["profile"], "ros2");
  EXPECT_EQ(bag["compression"], nlohmann::json::array({"zstd"}));
  const std::map<std::string, std::string> expected = {
      {"/clock", "rosgraph_msgs/msg/Clock"},
      {ns + "/joint_states", "sensor_msgs/msg/JointState"},
      {ns + "/joint_commands", "snake_msgs/msg/JointCommand"},
      {ns + "/controller_state", "snake_msgs/msg/ControllerState"},
      {ns + "/ground_truth", "snake_msgs/msg/BodyState"},
      {ns + "/module_feedback", "snake_msgs/msg/ModuleFeedbackArray"},
      {ns + "/module_commands", "snake_msgs/msg/ModuleCommandArray"},
      {ns + "/hal_diagnostics", "snake_msgs/msg/HalDiagnostics"},
      {ns + "/controller/transition_event", "lifecycle_msgs/msg/TransitionEvent"},
      {"/tf", "tf2_msgs/msg/TFMessage"},
      {ns + "/robot_description", "std_msgs/msg/String"},
      {ns + "/obstacles", "visualization_msgs/msg/MarkerArray"}};
  for (const auto& [topic, type] : expected) {
    ASSERT_TRUE(bag["topics"].contains(topic)) << topic;
    EXPECT_EQ(bag["topics"][topic]["schema"], type) << topic;
    EXPECT_EQ(bag["topics"][topic]["schema_encoding"], "ros2msg");
    EXPECT_GT(bag["topics"][topic]["count"].get<int>(), 0) << topic;
    EXPECT_EQ(listed[topic]["messages"], bag["topics"][topic]["count"]) << topic;  // summary.json says the same
    EXPECT_EQ(listed[topic]["type"], type);
  }
  // The robot on screen: /tf has world -> link_00..link_16 with every ground truth (the
  // simulator) and odom -> base_link (the controller's odometry), the URDF is latched once, and
  // the field has one marker per obstacle of obstacles.csv.
  int world = 0, odom = 0;
  // Kept in a variable: a range-for over read_mcap(...)["dump"] would dangle.
  const auto tf = snake_dc::test::read_mcap((run / "run.mcap").string(), "/tf");
  for (const auto& m : tf["dump"]) {
    const auto& transforms = m["message"]["transforms"];
    ASSERT_FALSE(transforms.empty());
    if (transforms[0]["header"]["frame_id"] == "world") {
      ASSERT_EQ(transforms.size(), 17u);
      EXPECT_EQ(transforms[16]["child_frame_id"], "link_16");
      ++world;
    } else {
      ASSERT_EQ(transforms.size(), 1u);
      EXPECT_EQ(transforms[0]["header"]["frame_id"], "odom");
      EXPECT_EQ(transforms[0]["child_frame_id"], "base_link");
      ++odom;
    }
  }
  EXPECT_EQ(world, bag["topics"][ns + "/ground_truth"]["count"].get<int>());
  EXPECT_GT(odom, 0);
  EXPECT_EQ(world + odom, bag["topics"]["/tf"]["count"].get<int>());
  EXPECT_EQ(bag["topics"][ns + "/robot_description"]["count"], 1);
  EXPECT_NE(bag["topics"][ns + "/robot_description"]["first"]["message"]["data"].get<std::string>().find("<robot"),
            std::string::npos);
  std::ifstream obstacles(run / "obstacles.csv");
  const long obstacle_rows =
      std::count(std::istreambuf_iterator<char>(obstacles), std::istreambuf_iterator<char>(), '\n') - 1;
  EXPECT_EQ(static_cast<long>(bag["topics"][ns + "/obstacles"]["first"]["message"]["markers"].size()), obstacle_rows);
  EXPECT_EQ(bag["topics"][ns + "/obstacles"]["first"]["message"]["markers"][0]["type"], 3);  // CYLINDER

  // Lifecycle: 4 transitions (configure, activate, deactivate, shutdown...) with start and goal events.
  EXPECT_GE(bag["topics"][ns + "/controller/transition_event"]["count"].get<int>(), 4);

  // The joint states against joint_states.csv (6 significant digits), matched by stamp.
  std::map<long long, std::vector<double>> bag_positions;  // stamp in µs -> positions
  for (const auto& m : bag["dump"]) {
    const auto& stamp = m["message"]["header"]["stamp"];
    const long long us = stamp["sec"].get<long long>() * 1000000 + stamp["nsec"].get<long long>() / 1000;
    bag_positions[us] = m["message"]["position"].get<std::vector<double>>();
  }
  std::ifstream csv(run / "joint_states.csv");
  std::string line;
  std::getline(csv, line);
  int rows = 0, matched = 0;
  while (std::getline(csv, line)) {
    std::stringstream cells(line);
    std::string cell;
    std::vector<double> v;
    while (std::getline(cells, cell, ',')) v.push_back(std::stod(cell));
    ++rows;
    auto it = bag_positions.find(std::llround(v[0] * 1e6));
    if (it == bag_positions.end()) continue;
    ++matched;
    ASSERT_EQ(it->second.size(), 16u);
    for (std::size_t i = 0; i < 16; ++i) EXPECT_NEAR(it->second[i], v[1 + i], 1e-5 * std::abs(v[1 + i]) + 1e-9) << line;
  }
  ASSERT_GT(rows, 700);  // 4 s at 200 Hz
  // Every joint state the CSV has, the bag has, with the same values; and no other stamp. (Counts
  // of samples differ by a few: before activation the HAL repeats the stamp-0 state at its idle
  // rate, and the two recorders start hearing it at slightly different moments.)
  EXPECT_EQ(matched, rows);
  std::set<long long> csv_stamps;
  std::ifstream again(run / "joint_states.csv");
  std::getline(again, line);
  while (std::getline(again, line)) csv_stamps.insert(std::llround(std::stod(line.substr(0, line.find(','))) * 1e6));
  EXPECT_EQ(csv_stamps.size(), bag_positions.size());
}
