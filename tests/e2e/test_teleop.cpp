// Driving the simulated snake from a terminal: snake_launch runs launch/teleop_demo.yaml
// (realtime, open 3D ground), `snakectl teleop` runs in a pseudo-terminal, and the keys it is
// typed turn the body the way teleop_twist_keyboard's bindings say: 'u' (ahead and left) turns it
// counter-clockwise, 'o' (ahead and right) clockwise. Heading: the planar virtual chassis of the
// recorded link positions (geometry::body_heading).
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "../helpers/ground_truth_series.hpp"
#include "../helpers/test_support.hpp"

using namespace snake_dc::test;
namespace fs = std::filesystem;

TEST(Teleop, SnakectlTeleopInATerminalTurnsTheSnakeTheWayTheKeysSay) {
  const std::string ns = unique("/teleop");
  const fs::path out = fs::temp_directory_path() / fresh("teleop_run");
  ChildProcess launch({built("tools/snake_launch"), source("config/launch/teleop_demo.yaml"), "--duration", "17",
                       "--no-plots", "--no-video", "--no-bag", "--output", out.string(), "--namespace", ns,
                       // Realtime on a loaded host (CI, the suite beside a demo): wall-clock timeouts
                       // with the lockstep margin (params/hal_lockstep.yaml), not a fault on a stall.
                       "-p", "hal:module_timeout:=2.0", "-p", "hal:command_lifetime:=2.0"});
  int terminal = -1;
  const std::string snakectl = built("tools/snakectl");
  const pid_t teleop = forkpty(&terminal, nullptr, nullptr, nullptr);
  ASSERT_GE(teleop, 0);
  if (teleop == 0) {
    execl(snakectl.c_str(), "snakectl", "--namespace", ns.c_str(), "teleop", static_cast<char*>(nullptr));
    _exit(127);
  }
  auto now = [&] { return last_ground_truth_time(out); };
  auto type = [&](const char* keys) {
    ASSERT_EQ(write(terminal, keys, std::strlen(keys)), static_cast<ssize_t>(std::strlen(keys)));
  };
  ASSERT_TRUE(wait_until([&] { return now() > 1.0; }, std::chrono::seconds(60))) << launch.output();
  type("u");
  const double left_from = now();
  ASSERT_TRUE(wait_until([&] { return now() > left_from + 7.0; }, std::chrono::seconds(60))) << launch.output();
  type("o");
  const double right_from = now();
  ASSERT_TRUE(wait_until([&] { return now() > right_from + 7.0; }, std::chrono::seconds(60))) << launch.output();
  type("k\x03");
  int status = 0;
  char drain[4096];
  ASSERT_TRUE(wait_until([&] {
    while (read(terminal, drain, sizeof drain) > 0) {
    }
    return waitpid(teleop, &status, WNOHANG) == teleop;
  }));
  close(terminal);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_EQ(launch.wait(std::chrono::seconds(60)), 0) << launch.output();
  const auto series = headings(out);
  // After the 1 s ramp the turn rate at full angular.z (offset 0.3 rad) is ~0.24 rad/s.
  const double left = turned(series, left_from, right_from),
               right = turned(series, right_from + 0.5, series.back().first);
  std::printf("'u': %+.3f rad, 'o': %+.3f rad\n", left, right);
  EXPECT_GT(left, 0.5);
  EXPECT_LT(right, -0.5);
  fs::remove_all(out);
}
