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
#include <mutex>
#include <sstream>

#include "../helpers/ground_truth_series.hpp"
#include "../helpers/test_support.hpp"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"

using namespace snake_dc::test;
using namespace snake_dc::runtime;
namespace fs = std::filesystem;

TEST(Teleop, SnakectlTeleopInATerminalTurnsTheSnakeTheWayTheKeysSay) {
  const std::string ns = unique("/teleop");
  const fs::path out = fresh_dir("teleop_run");
  ChildProcess launch({built("snake_launch"), source("config/launch/teleop_demo.yaml"), "--duration", "25",
                       "--no-plots", "--no-video", "--no-bag", "--output", out.string(), "--namespace", ns,
                       // Realtime on a loaded host (CI, the suite beside a demo): wall-clock timeouts
                       // with the lockstep margin (params/hal_lockstep.yaml), not a fault on a stall.
                       "-p", "hal:module_timeout:=2.0", "-p", "hal:command_lifetime:=2.0",
                       // and the deadman too: a teleop starved for 0.5 s stopped the turn under the
                       // whole suite beside the demo ('u' +0.48 rad, 'o' -0.32); the deadman itself
                       // is tested in tests/controller/test_teleop.cpp.
                       "-p", "controller:cmd_vel_timeout:=2.0"});
  int terminal = -1;
  const std::string snakectl = built("snakectl");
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
  // What the controller drives (controller_state.teleop_motion): the left window starts when the
  // controller has the first key's twist, not when it was typed. On a loaded host the teleop's
  // participant may take seconds of the run to be discovered (seen beside the demo: 'u' typed at
  // once turned the body 0.03 rad in its 7 s).
  std::mutex motion_mutex;
  std::string motion;
  DdsParticipant observer("teleop_observer");
  Subscription<snake_msgs::msg::ControllerStatePubSubType> state(
      observer, topic_to_dds(ns + "/controller_state"), QosProfile::sensor_data(),
      [&](const snake_msgs::msg::ControllerState& m, const auto&) {
        std::lock_guard<std::mutex> lock(motion_mutex);
        motion = m.teleop_motion();
      });
  auto driving = [&](const std::string& wanted) {
    return wait_until(
        [&] {
          std::lock_guard<std::mutex> lock(motion_mutex);
          return motion == wanted;
        },
        std::chrono::seconds(60));
  };
  ASSERT_TRUE(wait_until([&] { return now() > 1.0; }, std::chrono::seconds(60))) << launch.output();
  type("u");
  ASSERT_TRUE(driving("forward")) << motion << "\n" << launch.output();
  const double left_from = now();
  ASSERT_TRUE(wait_until([&] { return now() > left_from + 7.0; }, std::chrono::seconds(60))) << launch.output();
  type("o");  // the same motion ("forward"), from a teleop already heard: taken at once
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
