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
std::string snakectl() { return built("snakectl"); }
std::string probe() { return built("lifecycle_probe"); }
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
  EXPECT_EQ(out,
            "- configure [1]\n\tStart: unconfigured\n\tGoal: configuring\n"
            "- shutdown [5]\n\tStart: unconfigured\n\tGoal: shuttingdown\n");
  EXPECT_EQ(run_command({snakectl(), "lifecycle", "set", fqn, "activate"}, out), 1);
  EXPECT_NE(out.find("Unknown transition requested, available ones are:\n- configure [1]\n- shutdown [5]"),
            std::string::npos)
      << out;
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
  ASSERT_TRUE(snake_dc::test::wait_until(
      [&] { return component.output().find("autostart: active") != std::string::npos; }, milliseconds(10000)))
      << component.output();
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
  EXPECT_NE(out.find(file + ":3: parameter 'gain': expected a double in [0.0, 10.0], got 'high'"), std::string::npos)
      << out;
}

TEST(ComponentProcess, UnknownArgumentIsRefused) {
  std::string out;
  EXPECT_EQ(run_command({probe(), "--frobnicate"}, out), 2);
  EXPECT_NE(out.find("lifecycle_probe: The following argument was not expected: --frobnicate\n"
                     "usage: lifecycle_probe [OPTIONS]\nRun with --help for more information.\n"),
            std::string::npos)
      << out;
}

// snakectl's node and param verbs print what ros2 prints, and work with either rmw's service format.
TEST(ComponentProcess, SnakectlNodeAndParamVerbsWithEitherRmw) {
  const std::string name = unique("probe_param");
  const std::string fqn = "/snake/" + name;
  ChildProcess component({probe(), "--name", name});
  ASSERT_TRUE(component.started());
  std::string out;
  // `node info` is a snapshot of the graph (as ros2's): wait until the node has made its last
  // endpoints (its /diagnostics writer and parameter services come after its lifecycle services;
  // a slow host, or a sanitizer, shows the node half made for seconds).
  ASSERT_TRUE(snake_dc::test::wait_until(
      [&] {
        return run_command({snakectl(), "node", "info", fqn}, out) == 0 &&
               out.find("/diagnostics: ") != std::string::npos &&
               out.find("/set_parameters_atomically: ") != std::string::npos;
      },
      milliseconds(60000)))
      << out;
  EXPECT_NE(out.find(fqn + "\n  Subscribers:\n  Publishers:\n    /diagnostics: diagnostic_msgs/msg/DiagnosticArray\n"
                           "    /parameter_events: rcl_interfaces/msg/ParameterEvent\n"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("  Service Servers:\n    " + fqn + "/change_state: lifecycle_msgs/srv/ChangeState\n"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("    " + fqn + "/set_parameters_atomically: rcl_interfaces/srv/SetParametersAtomically\n"),
            std::string::npos)
      << out;
  // `snakectl diagnostics`: the node's status as `ros2 topic echo /diagnostics` prints it.
  ASSERT_EQ(run_command({snakectl(), "diagnostics", "--once", "--timeout", "10"}, out), 0) << out;
  EXPECT_NE(out.find("status:\n  -\n    level: 0\n    name: " + fqn + "\n    message: ok\n    hardware_id: " + fqn +
                     "\n    values:\n    -\n      key: lifecycle_state\n      value: unconfigured\n"),
            std::string::npos)
      << out;
  for (const std::string rmw : {"fastrtps", "cyclonedds"}) {
    SCOPED_TRACE(rmw);
    ASSERT_EQ(run_command({snakectl(), "--rmw", rmw, "param", "list", fqn}, out), 0) << out;
    EXPECT_EQ(out,
              "  activate_result\n  configure_delay\n  configure_result\n  deactivate_delay\n  gain\n  use_sim_time\n");
    ASSERT_EQ(run_command({snakectl(), "--rmw", rmw, "param", "get", fqn, "gain"}, out), 0) << out;
    EXPECT_EQ(out, rmw == "fastrtps" ? "Double value is: 1.0\n" : "Double value is: 2.5\n");
    ASSERT_EQ(run_command({snakectl(), "--rmw", rmw, "param", "set", fqn, "gain", "2.5"}, out), 0) << out;
    EXPECT_EQ(out, "Set parameter successful\n");
    EXPECT_EQ(run_command({snakectl(), "--rmw", rmw, "param", "set", fqn, "gain", "11"}, out), 1) << out;
    EXPECT_EQ(out, "Setting parameter failed: parameter 'gain': expected a double in [0.0, 10.0], got 11.0\n");
    EXPECT_EQ(run_command({snakectl(), "--rmw", rmw, "param", "set", fqn, "gain", "high"}, out), 1) << out;
    EXPECT_EQ(out,
              "Setting parameter failed: Wrong parameter type, parameter {gain} is of type {double}, "
              "setting it to {string} is not allowed.\n");
    ASSERT_EQ(run_command({snakectl(), "--rmw", rmw, "param", "describe", fqn, "gain"}, out), 0) << out;
    EXPECT_EQ(out,
              "Parameter name: gain\n  Type: double\n  Description: a bounded test value\n  Constraints:\n"
              "    Min value: 0.0\n    Max value: 10.0\n    read at configure: set it while unconfigured\n");
    ASSERT_EQ(run_command({snakectl(), "--rmw", rmw, "lifecycle", "get", fqn}, out), 0) << out;
    EXPECT_EQ(out, "unconfigured [1]\n");
  }
  ASSERT_EQ(run_command({snakectl(), "param", "dump", fqn}, out), 0) << out;
  EXPECT_EQ(out,
            fqn +
                ":\n  ros__parameters:\n    activate_result: \"success\"\n    configure_delay: 0\n"
                "    configure_result: \"success\"\n    deactivate_delay: 0\n    gain: 2.5\n    use_sim_time: false\n");
  EXPECT_EQ(run_command({snakectl(), "param", "get", fqn, "nope"}, out), 1);
  EXPECT_EQ(out, "Parameter not set.\n");
  EXPECT_EQ(run_command({snakectl(), "node", "info", "/snake/" + unique("nobody"), "--timeout", "1"}, out), 1);
  EXPECT_EQ(out, "Unable to find node '/snake/" + unique("nobody") + "'\n");
  component.signal(SIGTERM);
  EXPECT_EQ(component.wait(milliseconds(10000)), 0) << component.output();
}
