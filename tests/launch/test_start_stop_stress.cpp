// The start-stop stress, short (the long run is in docs/reliability.md): the demo's nodes and the
// bridge through their lifecycles in new processes and snake_launch up and down, beside a busy
// core, without a problem; and a node that crashes in configure is counted, named with its signal.
#include <gtest/gtest.h>

#include <filesystem>

#include "../helpers/test_support.hpp"
#include "snake_dc/launch/start_stop_stress.hpp"

using namespace snake_dc;
using namespace snake_dc::test;

TEST(StartStopStress, TheDemosNodesAndTheLauncherCycleWithoutAProblem) {
  std::string out;
  const std::string ns = "/" + fresh("stress");
  ASSERT_EQ(
      run_command({built("snake_lifecycle_stress"), source("config/launch/peg_array_demo.yaml"), "--cycles", "2",
                   "--launcher-cycles", "2", "--busy", "--viewer", std::to_string(free_port()), "--namespace", ns},
                  out, std::chrono::seconds(240)),
      0)
      << out;
  EXPECT_NE(out.find("nodes: 2 cycles, 40 transitions, slowest"), std::string::npos) << out;
  EXPECT_NE(out.find("snake_launch: 2 cycles, 2 transitions, slowest"), std::string::npos) << out;
  EXPECT_TRUE(launch::processes_with_argument(ns).empty());
}

TEST(StartStopStress, ANodeThatCrashesInConfigureIsCountedWithItsSignal) {
  launch::LaunchSpec spec;
  spec.ns = "/" + fresh("stress_crash");
  for (const char* name : {"first", "second"}) {
    launch::NodeSpec n;
    n.name = name;
    n.executable = "lifecycle_probe";
    spec.nodes.push_back(n);
  }
  spec.nodes[1].overrides = {"configure_result:=crash"};
  const auto dir = std::filesystem::temp_directory_path() / fresh("stress_crash_logs");
  const launch::StressReport r = launch::stress_nodes(spec, 2, dir.string());
  EXPECT_EQ(r.cycles, 2);
  std::string all;
  for (const auto& p : r.problems) all += p + "\n";
  ASSERT_EQ(r.problems.size(), 4u) << all;  // per cycle: the configure, and the process found dead
  EXPECT_EQ(r.problems[0].rfind("second configure, cycle 1: died during configure: killed by signal 11 (SIGSEGV)", 0),
            0u)
      << r.problems[0];
  EXPECT_EQ(r.problems[1], "second killed by signal 11 (SIGSEGV) before its SIGTERM, cycle 1");
  EXPECT_TRUE(launch::processes_with_argument(spec.ns).empty());
}
