// snake_launch as a user meets it when a component dies or Ctrl-C comes during bring-up: two test
// probes (tests/helpers/lifecycle_probe.cpp) as the launch's nodes, one told to crash in its
// configure or to take 30 s over it.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/launch/start_stop_stress.hpp"

using namespace snake_dc::test;
using snake_dc::launch::processes_with_argument;
using std::chrono::milliseconds;
namespace fs = std::filesystem;

namespace {

/// A launch file of two probes, "first" and "second", under its own namespace and output folder.
struct ProbeLaunch {
  std::string ns = "/" + fresh("launch_probes");
  fs::path dir = fresh_dir("launch_probes_run");
  fs::path file = dir / "probes.yaml";
  ProbeLaunch() {
    fs::create_directories(dir);
    std::ofstream(file) << "launch:\n  name: probes\n  namespace: " << ns
                        << "\n  duration: 0.0\n  output_dir: " << dir.string()
                        << "\n  plots: false\n  nodes:\n    - {name: first, executable: lifecycle_probe}\n"
                           "    - {name: second, executable: lifecycle_probe}\n";
  }
  std::vector<std::string> argv(const std::string& second_override) const {
    return {built("snake_launch"), file.string(), "--no-bag", "--no-video", "-p", "second:" + second_override};
  }
};

}  // namespace

TEST(LaunchSession, ANodeThatCrashesInConfigureEndsTheLaunchAtOnceNamingTheSignal) {
  const ProbeLaunch probes;
  ChildProcess launch(probes.argv("configure_result:=crash"));
  ASSERT_TRUE(
      wait_until([&] { return launch.output().find("configure second") != std::string::npos; }, milliseconds(20000)))
      << launch.output();
  const auto seen = std::chrono::steady_clock::now();
  EXPECT_EQ(launch.wait(milliseconds(20000)), 1) << launch.output();
  // The crash comes at once; what is timed is how soon the launch sees it and stops the first.
  EXPECT_LT(std::chrono::steady_clock::now() - seen, milliseconds(3000)) << launch.output();
  EXPECT_NE(launch.output().find("snake_launch: second died during configure: killed by signal 11 (SIGSEGV) (log: "),
            std::string::npos)
      << launch.output();
  EXPECT_TRUE(processes_with_argument(probes.ns).empty()) << "a node outlived its launch";
}

TEST(LaunchSession, CtrlCDuringASlowConfigureEndsTheLaunchWithinTwoSeconds) {
  const ProbeLaunch probes;
  ChildProcess launch(probes.argv("configure_delay:=30"));
  ASSERT_TRUE(
      wait_until([&] { return launch.output().find("configure second") != std::string::npos; }, milliseconds(20000)))
      << launch.output();
  ASSERT_TRUE(wait_until([&] { return processes_with_argument(probes.ns).size() == 2; }, milliseconds(5000)));
  const auto interrupted = std::chrono::steady_clock::now();
  launch.signal(SIGINT);
  EXPECT_EQ(launch.wait(milliseconds(10000)), 130) << launch.output();
  EXPECT_LT(std::chrono::steady_clock::now() - interrupted, promised(milliseconds(2000))) << launch.output();
  EXPECT_NE(launch.output().find("snake_launch: interrupted during bring-up (second: interrupted during configure)"),
            std::string::npos)
      << launch.output();
  EXPECT_TRUE(processes_with_argument(probes.ns).empty()) << "a node outlived its launch";
}

TEST(LaunchSession, ASecondCtrlCKillsEveryComponentAtOnce) {
  const ProbeLaunch probes;
  ChildProcess launch(probes.argv("deactivate_delay:=30"));  // the orderly end would take 10 s
  ASSERT_TRUE(wait_until([&] { return launch.output().find("all active") != std::string::npos; }, milliseconds(20000)))
      << launch.output();
  launch.signal(SIGINT);
  ASSERT_TRUE(wait_until([&] { return launch.output().find("deactivating") != std::string::npos; }, milliseconds(5000)))
      << launch.output();
  const auto again = std::chrono::steady_clock::now();
  launch.signal(SIGINT);
  EXPECT_EQ(launch.wait(milliseconds(10000)), 130) << launch.output();
  EXPECT_LT(std::chrono::steady_clock::now() - again, promised(milliseconds(2000))) << launch.output();
  EXPECT_NE(launch.output().find("snake_launch: second interrupt: killing every component now"), std::string::npos)
      << launch.output();
  EXPECT_TRUE(wait_until([&] { return processes_with_argument(probes.ns).empty(); }, promised(milliseconds(2000))))
      << "a node outlived its launch";
}
