// However a launch ends, no process it started outlives it. Realtime runs through snake_launch
// and the real component processes, on loopback.
#include "fault_test_support.hpp"

using namespace snake_dc::test;
using namespace snake_dc::test::faults;

TEST(ProcessLifetimes, KillNineOfTheLaunchTakesItsComponentsWithIt) {
  Launch launch;
  ASSERT_TRUE(launch.active()) << launch.process->output();
  ASSERT_EQ(processes_with(launch.ns).size(), 3u);  // the components (snake_launch reads the namespace from its file)
  launch.process->signal(SIGKILL);
  EXPECT_TRUE(wait_until([&] { return processes_with(launch.ns).empty(); }, milliseconds(10000)))
      << processes_with(launch.ns).size() << " left";
}

TEST(ProcessLifetimes, SigtermEndsTheRunWithItsSummaryAndNothingLeft) {
  Launch launch;
  ASSERT_TRUE(launch.active()) << launch.process->output();
  launch.process->signal(SIGTERM);
  EXPECT_EQ(launch.process->wait(milliseconds(30000)), 0) << launch.process->output();
  EXPECT_TRUE(processes_with(launch.ns).empty());
  EXPECT_EQ(summary_of(launch.run_dir())["interrupted"], true);
}

TEST(ProcessLifetimes, AFailedConfigureLeavesNothingRunning) {
  Launch launch({}, {"-p", "controller:lateral.stiffness:=-1"});
  EXPECT_EQ(launch.process->wait(milliseconds(60000)), 1) << launch.process->output();
  EXPECT_NE(launch.process->output().find("controller failed to configure"), std::string::npos);
  EXPECT_TRUE(processes_with(launch.ns).empty());
}
