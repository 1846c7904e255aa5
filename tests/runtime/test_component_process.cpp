// A component as its own process, driven by snakectl across processes; SIGTERM shutdown.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>

#include "../helpers/test_support.hpp"

using snake_dc::test::built;
using snake_dc::test::ChildProcess;
using snake_dc::test::run_command;
using snake_dc::test::unique;
using std::chrono::milliseconds;

namespace {
std::string snakectl() { return built("tools/snakectl"); }
std::string probe() { return built("tests/lifecycle_probe"); }
}  // namespace

TEST(ComponentProcess, SnakectlDrivesLifecycleAcrossProcesses) {
  const std::string name = unique("probe");
  const std::string fqn = "/snake/" + name;
  ChildProcess component({probe(), "--name", name});
  ASSERT_TRUE(component.started());
  std::string out;
  ASSERT_EQ(run_command({snakectl(), "lifecycle", "get", fqn}, out), 0) << out << component.output();
  EXPECT_EQ(out, "unconfigured [1]\n");
  ASSERT_EQ(run_command({snakectl(), "lifecycle", "list", name}, out), 0) << out;  // relative name
  EXPECT_EQ(out, "- configure [1]\n\tStart: unconfigured\n\tGoal: configuring\n"
                 "- shutdown [5]\n\tStart: unconfigured\n\tGoal: shuttingdown\n");
  EXPECT_EQ(run_command({snakectl(), "lifecycle", "set", fqn, "activate"}, out), 1);
  EXPECT_NE(out.find("Unknown transition requested, available ones are:\n- configure [1]\n- shutdown [5]"),
            std::string::npos) << out;
  ASSERT_EQ(run_command({snakectl(), "lifecycle", "set", fqn, "configure"}, out), 0) << out;
  EXPECT_EQ(out, "Transitioning successful\n");
  ASSERT_EQ(run_command({snakectl(), "lifecycle", "get", fqn}, out), 0);
  EXPECT_EQ(out, "inactive [2]\n");
  ASSERT_EQ(run_command({snakectl(), "lifecycle", "set", fqn, "3"}, out), 0) << out;
  ASSERT_EQ(run_command({snakectl(), "lifecycle", "get", fqn}, out), 0);
  EXPECT_EQ(out, "active [3]\n");

  ASSERT_EQ(run_command({snakectl(), "node", "list"}, out), 0);
  EXPECT_NE(out.find(fqn + "\n"), std::string::npos) << out;
  ASSERT_EQ(run_command({snakectl(), "lifecycle", "nodes"}, out), 0);
  EXPECT_NE(out.find(fqn + "\n"), std::string::npos) << out;
  ASSERT_EQ(run_command({snakectl(), "topic", "list", "-t"}, out), 0);
  EXPECT_NE(out.find(fqn + "/heartbeat [sensor_msgs/msg/JointState]\n"), std::string::npos) << out;
  EXPECT_NE(out.find(fqn + "/transition_event [lifecycle_msgs/msg/TransitionEvent]\n"), std::string::npos) << out;

  ASSERT_EQ(run_command({snakectl(), "topic", "echo", fqn + "/heartbeat", "--once"}, out), 0) << out;
  EXPECT_NE(out.find("name:\n- probe\nposition:\n- "), std::string::npos) << out;
  EXPECT_NE(out.find("---\n"), std::string::npos);
  ASSERT_EQ(run_command({snakectl(), "topic", "hz", fqn + "/heartbeat", "--count", "2"}, out), 0) << out;
  const auto pos = out.rfind("average rate: ");
  ASSERT_NE(pos, std::string::npos) << out;
  const double rate = std::stod(out.substr(pos + 14));
  EXPECT_GT(rate, 35.0);  // 50 Hz nominal (sleep-paced), loose for a loaded CI machine
  EXPECT_LT(rate, 60.0);

  component.signal(SIGTERM);
  EXPECT_EQ(component.wait(milliseconds(10000)), 0) << component.output();
  EXPECT_NE(component.output().find("received SIGTERM, shutting down"), std::string::npos);
}

TEST(ComponentProcess, SnakectlTimesOutOnMissingNode) {
  std::string out;
  EXPECT_EQ(run_command({snakectl(), "lifecycle", "get", "/snake/" + unique("nobody"), "--timeout", "1"}, out), 1);
  EXPECT_NE(out.find("Node not found: /snake/" + unique("nobody")), std::string::npos) << out;
}

TEST(ComponentProcess, SigintFromActiveExitsCleanly) {
  ChildProcess component({probe(), "--name", unique("probe_int"), "--autostart"});
  ASSERT_TRUE(snake_dc::test::wait_until([&] {
    return component.output().find("autostart: active") != std::string::npos;
  }, milliseconds(10000))) << component.output();
  component.signal(SIGINT);
  EXPECT_EQ(component.wait(milliseconds(10000)), 0) << component.output();
}

TEST(ComponentProcess, AutostartWithBadParameterFileExitsWithItsError) {
  const std::string file = ::testing::TempDir() + "bad_probe.yaml";
  {
    std::ofstream f(file);
    f << "/**:\n  ros__parameters:\n    gain: high\n";
  }
  std::string out;
  EXPECT_EQ(run_command({probe(), "--name", unique("probe_bad"), "--params", file, "--autostart"}, out), 1);
  EXPECT_NE(out.find(file + ":3: parameter 'gain': expected a double in [0.0, 10.0], got 'high'"),
            std::string::npos) << out;
}

TEST(ComponentProcess, UnknownArgumentIsRefused) {
  std::string out;
  EXPECT_EQ(run_command({probe(), "--frobnicate"}, out), 2);
  EXPECT_NE(out.find("lifecycle_probe: The following argument was not expected: --frobnicate\n"
                     "usage: lifecycle_probe [OPTIONS]\nRun with --help for more information.\n"),
            std::string::npos) << out;
}
