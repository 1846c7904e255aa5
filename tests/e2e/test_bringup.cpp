// End to end through the real processes and DDS: snake_launch brings up simulator, HAL and
// controller, runs 10 s of sim time in lockstep, shuts down, and leaves a complete run folder.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <vector>

#include "../helpers/mcap_reader.hpp"
#include "../helpers/test_support.hpp"

namespace fs = std::filesystem;
using snake_dc::test::built;
using snake_dc::test::first_csv_row;
using snake_dc::test::fresh;
using snake_dc::test::fresh_dir;
using snake_dc::test::run_command;
using snake_dc::test::source;

namespace {

fs::path only_run(const fs::path& dir) {
  std::vector<fs::path> runs;
  for (const auto& e : fs::directory_iterator(dir)) runs.push_back(e.path());
  return runs.size() == 1 ? runs[0] : fs::path();
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double json_number(const std::string& json, const std::string& key) {
  const auto pos = json.find("\"" + key + "\": ");
  return pos == std::string::npos ? NAN : std::stod(json.substr(pos + key.size() + 4));
}

}  // namespace

TEST(Bringup, PegArrayRunThroughRealProcesses) {
  const fs::path out = fresh_dir("e2e");
  std::string log;
  const std::string ns = "/" + fresh("e2e");
  const int code = run_command({built("snake_launch"), source("config/launch/peg_array_demo.yaml"), "--duration", "10",
                                "--output", out.string(), "--namespace", ns},
                               log, std::chrono::milliseconds(240000));
  ASSERT_EQ(code, 0) << log;
  for (const char* n : {"sim", "hal", "controller"})
    EXPECT_NE(log.find(std::string("configure ") + n + " ok"), std::string::npos) << log;
  EXPECT_NE(log.find("all active"), std::string::npos);
  const fs::path run = only_run(out);
  ASSERT_FALSE(run.empty());
  for (const char* f :
       {"summary.json", "run.mcap", "run.mp4", "joint_states.csv", "joint_commands.csv", "controller_state.csv",
        "ground_truth.csv", "obstacles.csv", "regions.csv", "path.png", "absition.png", "regions.png", "amplitude.png",
        "params/launch.yaml", "logs/sim.log", "logs/hal.log", "logs/controller.log"})
    EXPECT_TRUE(fs::exists(run / f)) << f;
  const std::string summary = slurp(run / "summary.json");
  EXPECT_NEAR(json_number(summary, "sim_time_s"), 10.0, 0.05);
  EXPECT_GT(json_number(summary, "displacement_m"), 0.1) << summary;
  // Forward: from the tail toward the head at the start (the demo's start pose is drawn from a seed).
  const auto xy = summary.find("\"displacement_xy_m\": [");
  ASSERT_NE(xy, std::string::npos);
  const std::string pair = summary.substr(xy + 22);
  const double dx = std::stod(pair), dy = std::stod(pair.substr(pair.find(',') + 1));
  std::string header;
  const std::vector<double> v = first_csv_row((run / "ground_truth.csv").string(), &header);
  ASSERT_EQ(v.size(), 7u + 4u * 17u) << header;  // t,cx,cy,cz,vx,vy,contacts, x,y per link, z per link, roll per link
  const double fx = v[7] - v[7 + 2 * 16], fy = v[8] - v[8 + 2 * 16];  // head minus tail
  EXPECT_GT((dx * fx + dy * fy) / std::hypot(fx, fy), 0.1) << summary;
  EXPECT_EQ(json_number(summary, "controller_joint_states"), 0.0);
  // The controller state shows travelling windows: many distinct ids over 10 s.
  std::set<std::string> windows;
  std::ifstream cs(run / "controller_state.csv");
  std::string line;
  std::getline(cs, line);
  while (std::getline(cs, line)) {
    std::stringstream fields(line);
    std::string t, strategy, holding, plane, id;
    std::getline(fields, t, ',');
    std::getline(fields, strategy, ',');
    std::getline(fields, holding, ',');
    std::getline(fields, plane, ',');
    std::getline(fields, id, ',');
    windows.insert(plane + id);
  }
  EXPECT_GE(windows.size(), 5u);
  // Samples between the processes travel by shared memory alone (udp_unless_shared_memory.hpp):
  // the HAL's last /diagnostics counts the UDP datagrams it received: discovery only (a few
  // hundred, more with other participants in the domain), fewer than the module_feedback frames
  // alone, where Fast DDS's own UDPv4 had sent it every frame and every joint command by UDP too.
  const auto bag = snake_dc::test::read_mcap((run / "run.mcap").string(), "/diagnostics");
  const long frames = bag["topics"][ns + "/module_feedback"]["count"].get<long>();
  long hal_udp = -1;
  for (const auto& m : bag["dump"])
    for (const auto& status : m["message"]["status"])
      if (status["name"] == ns + "/hal")
        for (const auto& kv : status["values"])
          if (kv["key"] == "udp_datagrams_received") hal_udp = std::stol(kv["value"].get<std::string>());
  ASSERT_GT(frames, 1500);  // 10 s at 200 Hz
  ASSERT_GE(hal_udp, 0) << "no /diagnostics of " << ns << "/hal in run.mcap";
  EXPECT_LT(hal_udp, frames) << "module_feedback frames";
  std::cerr << "HAL: " << hal_udp << " UDP datagrams, " << frames << " module_feedback frames\n";
  // Clean shutdown: every component went through its lifecycle shutdown.
  for (const char* n : {"sim", "hal", "controller"})
    EXPECT_NE(slurp(run / "logs" / (std::string(n) + ".log")).find("received SIGTERM, shutting down"),
              std::string::npos)
        << n;
}

TEST(Bringup, FailedConfigureStopsTheLaunchWithItsError) {
  const fs::path out = fresh_dir("e2e_fail");
  std::string log;
  EXPECT_EQ(run_command({built("snake_launch"), source("config/launch/peg_array_demo.yaml"), "--duration", "1",
                         "--output", out.string(), "--no-plots", "--namespace", "/" + fresh("e2e"), "-p",
                         "sim:world_file:=worlds/missing.yaml"},
                        log, std::chrono::milliseconds(60000)),
            1);
  EXPECT_NE(log.find("sim failed to configure:\nparameter 'world_file': no such file 'worlds/missing.yaml'"),
            std::string::npos)
      << log;
}

TEST(Bringup, SingleProcessCompositionRuns) {
  const fs::path out = fresh_dir("e2e_single");
  std::string log;
  ASSERT_EQ(run_command({built("snake_launch"), source("config/launch/peg_array_demo.yaml"), "--duration", "3",
                         "--single-process", "--no-plots", "--output", out.string(), "--namespace", "/" + fresh("e2e")},
                        log, std::chrono::milliseconds(120000)),
            0)
      << log;
  EXPECT_NE(log.find("single process"), std::string::npos);
  // Ground truth every 20 ms of sim time from t = 0 to 3 s: 151 samples, none missed.
  EXPECT_EQ(json_number(slurp(only_run(out) / "summary.json"), "ground_truth_samples"), 151.0);
}
