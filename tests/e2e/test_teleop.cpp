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
#include <iterator>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/geometry/body_attitude.hpp"

using namespace snake_dc::test;
namespace fs = std::filesystem;

namespace {

/// (t, heading) of each complete row of the run's ground_truth.csv so far.
std::vector<std::pair<double, double>> headings(const fs::path& out) {
  std::vector<std::pair<double, double>> series;
  if (!fs::exists(out)) return series;
  for (const auto& run : fs::directory_iterator(out)) {
    std::ifstream in(run.path() / "ground_truth.csv");
    std::string line;
    if (!std::getline(in, line)) continue;
    std::vector<std::string> header;
    for (std::stringstream s(line); std::getline(s, line, ',');) header.push_back(line);
    const auto column = [&](const std::string& name) {
      return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
    };
    std::vector<std::size_t> xs, ys;
    for (int k = 0; column("x" + std::to_string(k)) < header.size(); ++k) {
      xs.push_back(column("x" + std::to_string(k)));
      ys.push_back(column("y" + std::to_string(k)));
    }
    while (std::getline(in, line)) {
      std::vector<double> cells;
      for (std::stringstream s(line); std::getline(s, line, ',');) cells.push_back(std::atof(line.c_str()));
      if (cells.size() < header.size()) break;  // a row still being written
      std::vector<Eigen::Vector3d> links;
      for (std::size_t k = 0; k < xs.size(); ++k) links.emplace_back(cells[xs[k]], cells[ys[k]], 0.0);
      series.emplace_back(cells[0], snake_dc::geometry::body_heading(links));
    }
  }
  return series;
}

/// Unwrapped heading change between sim times a and b.
double turned(const std::vector<std::pair<double, double>>& series, double a, double b) {
  double total = 0;
  for (std::size_t i = 1; i < series.size(); ++i)
    if (series[i].first > a && series[i].first <= b)
      total += snake_dc::geometry::angle_step(series[i - 1].second, series[i].second);
  return total;
}

}  // namespace

TEST(Teleop, SnakectlTeleopInATerminalTurnsTheSnakeTheWayTheKeysSay) {
  const std::string ns = unique("/teleop");
  const fs::path out = fs::temp_directory_path() / fresh("teleop_run");
  ChildProcess launch({built("tools/snake_launch"), source("config/launch/teleop_demo.yaml"), "--duration", "17",
                       "--no-plots", "--no-video", "--no-bag", "--output", out.string(), "--namespace", ns});
  int terminal = -1;
  const std::string snakectl = built("tools/snakectl");
  const pid_t teleop = forkpty(&terminal, nullptr, nullptr, nullptr);
  ASSERT_GE(teleop, 0);
  if (teleop == 0) {
    execl(snakectl.c_str(), "snakectl", "--namespace", ns.c_str(), "teleop", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Sim time of the last complete ground-truth row (reads only the file's tail).
  auto now = [&] {
    if (!fs::exists(out)) return -1.0;
    for (const auto& run : fs::directory_iterator(out)) {
      std::ifstream in(run.path() / "ground_truth.csv", std::ios::ate);
      const auto size = static_cast<std::streamoff>(in.tellg());
      if (size < 2) return -1.0;
      const std::streamoff from = std::max<std::streamoff>(0, size - 8192);
      in.seekg(from);
      std::string tail((std::istreambuf_iterator<char>(in)), {});
      const auto end = tail.rfind('\n');
      const auto begin = tail.rfind('\n', end == std::string::npos || end == 0 ? std::string::npos : end - 1);
      if (end == std::string::npos || begin == std::string::npos) return -1.0;
      return std::atof(tail.c_str() + begin + 1);
    }
    return -1.0;
  };
  auto type = [&](const char* keys) { ASSERT_EQ(write(terminal, keys, std::strlen(keys)), static_cast<ssize_t>(std::strlen(keys))); };
  ASSERT_TRUE(wait_until([&] { return now() > 1.0; }, std::chrono::seconds(60))) << launch.output();
  type("u");
  const double left_from = now();
  ASSERT_TRUE(wait_until([&] { return now() > left_from + 7.0; }, std::chrono::seconds(60)));
  type("o");
  const double right_from = now();
  ASSERT_TRUE(wait_until([&] { return now() > right_from + 7.0; }, std::chrono::seconds(60)));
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
  EXPECT_GT(turned(series, left_from, right_from), 0.5);
  EXPECT_LT(turned(series, right_from + 0.5, series.back().first), -0.5);
  fs::remove_all(out);
}
