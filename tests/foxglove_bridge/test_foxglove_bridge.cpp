// The Foxglove bridge of a running system, read by an independent client (npm's
// @foxglove/ws-protocol over npm's ws, Foxglove's ROS 2 CDR reader and writer:
// foxglove_client.mjs): the protocol's server info and channels with ros2msg schemas, joint states
// equal to what the run's joint_states.csv records, controller state, time, parameters read and
// set through the nodes' parameter services, a GaitCommand published through the bridge applied by
// the controller, refusals of what clients may not do; and the page it serves, in a real browser
// (Debian's chromium, headless, driven by npm's puppeteer-core: browser_check.mjs): the sim time
// it shows advances, and after its NC and then its PDC button the snake's pixels are in that
// mode's colour (the controller's state confirming the strategy each time); its strategy buttons
// and gaits are the controller's; a double click on the ground starts a Traverse goal.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/interfaces/message_definitions.hpp"

namespace fs = std::filesystem;
using namespace snake_dc::test;
using nlohmann::json;
using std::chrono::milliseconds;

namespace {

/// Runs the client with `args`; its JSON.
json client(int port, const std::vector<std::string>& args, int timeout_s = 40) {
  std::vector<std::string> argv = {"/usr/bin/env",
                                   "node",
                                   source("tests/foxglove_bridge/foxglove_client.mjs"),
                                   "ws://127.0.0.1:" + std::to_string(port),
                                   "--timeout",
                                   std::to_string(timeout_s)};
  argv.insert(argv.end(), args.begin(), args.end());
  std::string out;
  const int code = run_command(argv, out, milliseconds((timeout_s + 20) * 1000));
  const auto j = json::parse(out.substr(0, out.find('\n')), nullptr, false);
  EXPECT_EQ(code, 0) << out;
  EXPECT_FALSE(j.is_discarded()) << out;
  return j.is_discarded() ? json::object() : j;
}

/// `j` without its channels (their schemas are long), for failure messages.
std::string brief(json j) {
  j.erase("channels");
  return j.dump().substr(0, 3000);
}

}  // namespace

TEST(FoxgloveBridge, AnIndependentClientAndARealBrowserSeeTheRunningSystemAndSteerIt) {
  const std::string ns = "/" + fresh("foxglove");
  const fs::path out = fresh_dir("foxglove_runs");
  const int port = free_port();
  // Until stopped: on a loaded machine the browser's part alone can outlast a fixed run.
  ChildProcess launch({built("snake_launch"), source("config/launch/peg_array_demo.yaml"), "--namespace", ns,
                       "--duration", "0", "--no-plots", "--no-video", "--output", out.string(), "--viewer",
                       std::to_string(port), "-p", "sim:mode:=realtime"});
  ASSERT_TRUE(wait_until([&] { return launch.output().find("all active") != std::string::npos; }, milliseconds(60000)))
      << launch.output();
  EXPECT_NE(launch.output().find("live view: http://127.0.0.1:" + std::to_string(port) + "/"), std::string::npos);

  // 1. The protocol, the channels, the data.
  const json a = client(port, {"--topic", ns + "/joint_states", "--topic", ns + "/controller_state", "--count", "40",
                               "--get", ns + "/controller.strategy", "--get", ns + "/controller.lateral.amplitude"});
  ASSERT_TRUE(a.contains("serverInfo")) << brief(a);
  EXPECT_EQ(a["serverInfo"]["capabilities"], json({"time", "parameters", "clientPublish"}));
  EXPECT_EQ(a["serverInfo"]["supportedEncodings"], json({"cdr"}));
  for (const auto& [topic, type] :
       std::map<std::string, std::string>{{ns + "/joint_states", "sensor_msgs/msg/JointState"},
                                          {ns + "/controller_state", "snake_msgs/msg/ControllerState"},
                                          {"/tf", "tf2_msgs/msg/TFMessage"},
                                          {"/clock", "rosgraph_msgs/msg/Clock"},
                                          {ns + "/obstacles", "visualization_msgs/msg/MarkerArray"},
                                          {ns + "/robot_description", "std_msgs/msg/String"}}) {
    ASSERT_TRUE(a["channels"].contains(topic)) << topic << " " << a["channels"].dump();
    EXPECT_EQ(a["channels"][topic]["schemaName"], type);
    EXPECT_EQ(a["channels"][topic]["encoding"], "cdr");
    EXPECT_EQ(a["channels"][topic]["schemaEncoding"], "ros2msg");
    EXPECT_EQ(a["channels"][topic]["schema"], *snake_dc::interfaces::ros2_message_definition(type));
  }
  // The Foxglove layout we ship (config/foxglove/snake_dc.json): every topic it shows is one the
  // demo publishes, every topic it publishes on one the controller reads through the bridge.
  const json layout = json::parse(std::ifstream(source("config/foxglove/snake_dc.json")));
  std::vector<std::pair<std::string, bool>> named;  // topic, published by the layout
  const std::function<void(const json&)> walk = [&](const json& j) {
    if (!j.is_object() && !j.is_array()) return;
    for (auto it = j.begin(); it != j.end(); ++it) {
      const std::string key = j.is_object() ? it.key() : "";
      if (it->is_string() && (key == "topic" || key == "topicPath" || key == "value" ||
                              (key.size() > 5 && key.compare(key.size() - 5, 5, "Topic") == 0))) {
        const std::string path = it->get<std::string>();
        const bool published = key != "topicPath" && key != "value" && j.contains("layerId") == false &&
                               (key != "topic" || j.contains("publishRate"));
        named.emplace_back(path.substr(0, path.find('.')), published);
      }
      if (key == "topics")
        for (const auto& [topic, ignored] : it->items()) named.emplace_back(topic, false);
      walk(*it);
    }
  };
  walk(layout["configById"]);
  ASSERT_GT(named.size(), 8u);
  for (auto [topic, published] : named) {
    if (topic.rfind("/snake/", 0) == 0) topic = ns + topic.substr(6);
    if (published)
      EXPECT_TRUE(topic == ns + "/cmd_vel" || topic == ns + "/goal_pose") << "the layout publishes on " << topic;
    else
      EXPECT_TRUE(a["channels"].contains(topic)) << "the layout shows " << topic << ", which the demo does not publish";
  }
  ASSERT_EQ(a["messages"][ns + "/joint_states"].size(), 40u);
  ASSERT_EQ(a["messages"][ns + "/controller_state"].size(), 40u);
  EXPECT_EQ(a["messages"][ns + "/controller_state"][0]["message"]["strategy"], "ds");
  EXPECT_EQ(a["parameters"][ns + "/controller.strategy"], "ds");
  EXPECT_NEAR(a["parameters"][ns + "/controller.lateral.amplitude"].get<double>(), M_PI / 5, 1e-12);
  EXPECT_GT(a["times"].get<int>(), 0);  // the time capability: sim time
  EXPECT_GT(a["lastTime"].get<double>(), 0.0);

  // 2. A live parameter set through the bridge, read back from the node.
  const json b = client(port, {"--set", ns + "/controller.lateral.offset=0.05"});
  EXPECT_DOUBLE_EQ(b["parameters"][ns + "/controller.lateral.offset"].get<double>(), 0.05) << brief(b);
  EXPECT_TRUE(b["status"].empty()) << brief(b);
  const json refused = client(port, {"--set", ns + "/controller.lateral.mass=0.9"});  // read at configure
  ASSERT_EQ(refused["status"].size(), 1u) << brief(refused);
  EXPECT_EQ(refused["status"][0]["message"],
            "setParameters: " + ns +
                "/controller.lateral.mass: parameter 'lateral.mass' is read-only while the node is "
                "active: it is read at configure (set it while unconfigured)");
  EXPECT_DOUBLE_EQ(refused["parameters"][ns + "/controller.lateral.mass"].get<double>(), 0.75);  // unchanged

  // 3. A GaitCommand published through the bridge: the controller applies it (strategy nc).
  const fs::path schema = fs::path(::testing::TempDir()) / fresh("GaitCommand.msg");
  std::ofstream(schema) << *snake_dc::interfaces::ros2_message_definition("snake_msgs/msg/GaitCommand");
  const double a0 = M_PI / 5;
  const json gait = {
      {"header", {{"stamp", {{"sec", 0}, {"nanosec", 0}}}, {"frame_id", ""}}},
      {"strategy", "nc"},
      {"planar", true},
      {"lateral",
       {{"amplitude", a0},
        {"spatial_frequency", 2 * M_PI},
        {"temporal_frequency", 1.0},
        {"offset", 0.0},
        {"phase", 0.0}}},
      {"dorsal",
       {{"amplitude", 0.0}, {"spatial_frequency", 0.0}, {"temporal_frequency", 0.0}, {"offset", 0.0}, {"phase", 0.0}}}};
  const json c = client(port, {"--schema", "snake_msgs/msg/GaitCommand=" + schema.string(), "--publish",
                               ns + "/gait=snake_msgs/msg/GaitCommand=" + gait.dump(), "--topic",
                               ns + "/controller_state", "--count", "600"});
  EXPECT_EQ(c["published"], 1) << brief(c);
  EXPECT_EQ(c["messages"][ns + "/controller_state"].back()["message"]["strategy"], "nc");
  // Clients may not publish what the controller writes.
  const json d =
      client(port, {"--publish", ns + "/joint_commands=snake_msgs/msg/JointCommand={}", "--timeout", "3"}, 3);
  ASSERT_FALSE(d["status"].empty()) << brief(d);
  EXPECT_EQ(d["status"][0]["message"],
            "advertise: clients may publish " + ns + "/{cmd_vel, gait, joy}, not '" + ns + "/joint_commands'");

  // 4. The page, in a real browser.
  const fs::path shots = fresh_dir("live_page");
  fs::create_directories(shots);
  std::string text;
  ASSERT_EQ(run_command({"/usr/bin/env", "node", source("tests/foxglove_bridge/browser_check.mjs"),
                         "http://127.0.0.1:" + std::to_string(port) + "/", shots.string()},
                        text, milliseconds(360000)),
            0)
      << text;
  const json page = json::parse(text.substr(0, text.find('\n')));
  EXPECT_FALSE(page.contains("pageErrors")) << text;
  EXPECT_GT(page["simTimeLater"].get<double>(), page["simTimeStart"].get<double>() + 1.0) << text;
  EXPECT_GT(page["obstacles"].get<int>(), 100) << text;  // the peg field, from /obstacles
  EXPECT_EQ(page["nc"]["strategy"], "nc");
  EXPECT_GT(page["nc"]["pixels"]["nc"].get<int>(), 2000) << text;  // the snake, all in NC's colour
  EXPECT_LT(page["nc"]["pixels"]["pdc"].get<int>(), 20) << text;
  EXPECT_EQ(page["pdc"]["strategy"], "pdc");
  EXPECT_GT(page["pdc"]["pixels"]["pdc"].get<int>(), 2000) << text;  // and now all in PDC's
  EXPECT_LT(page["pdc"]["pixels"]["nc"].get<int>(), 20) << text;
  EXPECT_TRUE(fs::exists(shots / "live_pdc.png"));
  // The buttons are the strategy parameter's choices (ds_pdc too), the gaits those of gait_file.
  EXPECT_EQ(page["strategyChoices"], json::array({"nc", "pdc", "ndc", "ds", "ds_pdc"})) << text;
  EXPECT_EQ(page["strategyButtons"].size(), 5u) << text;
  EXPECT_NE(std::find(page["gaitChoices"].begin(), page["gaitChoices"].end(), "sidewinding"), page["gaitChoices"].end())
      << text;
  // The double click sent a goal_pose in odom that the controller made a Traverse goal of: its
  // feedback came back, some 0.3 m to go (the click was 0.3 m ahead of the body).
  const double to_go = page["goalFeedback"]["distance_remaining"].get<double>();
  EXPECT_GT(to_go, 0.1) << text;
  EXPECT_LT(to_go, 0.5) << text;

  launch.signal(SIGTERM);
  ASSERT_EQ(launch.wait(milliseconds(60000)), 0) << launch.output();
  // The joint states the client decoded are the run's: each one's stamp is a row of joint_states.csv
  // with the same positions (6 significant digits there).
  fs::path run;
  for (const auto& e : fs::directory_iterator(out)) run = e.path();
  std::map<long long, std::vector<double>> csv;
  for (const auto& v : snake_dc::test::csv_rows(run / "joint_states.csv"))
    csv[std::llround(v[0] * 1e6)] = std::vector<double>(v.begin() + 1, v.begin() + 17);
  int matched = 0;
  for (const auto& m : a["messages"][ns + "/joint_states"]) {
    const auto& stamp = m["message"]["header"]["stamp"];
    const long long us = stamp["sec"].get<long long>() * 1000000 + stamp["nsec"].get<long long>() / 1000;
    auto it = csv.find(us);
    ASSERT_NE(it, csv.end()) << "stamp " << us << " not in joint_states.csv";
    const auto position = m["message"]["position"].get<std::vector<double>>();
    for (std::size_t i = 0; i < 16; ++i) EXPECT_NEAR(position[i], it->second[i], 1e-5 * std::abs(it->second[i]) + 1e-9);
    ++matched;
  }
  EXPECT_EQ(matched, 40);
}
