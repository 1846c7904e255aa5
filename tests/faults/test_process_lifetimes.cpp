// However a launch ends, no process it started outlives it; a node with respawn comes back
// through the lifecycle (autostart) without restarting the others. Realtime runs through
// snake_launch and the real component processes, on loopback.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "../helpers/test_support.hpp"

namespace fs = std::filesystem;
using snake_dc::test::built;
using snake_dc::test::ChildProcess;
using snake_dc::test::fresh;
using snake_dc::test::source;
using snake_dc::test::wait_until;
using std::chrono::milliseconds;

namespace {

/// Live (not zombie) processes whose command line contains `needle`, as pids.
std::vector<pid_t> processes_with(const std::string& needle) {
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream cmd(e.path() / "cmdline");
    std::string line((std::istreambuf_iterator<char>(cmd)), std::istreambuf_iterator<char>());
    if (line.find(needle) == std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');
    if (close != std::string::npos && close + 2 < text.size() && text[close + 2] == 'Z') continue;
    out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

/// A realtime launch of the three components under namespace `ns`; the controller may respawn.
std::string write_launch(const std::string& ns, bool respawn_controller) {
  const fs::path file = fs::path(::testing::TempDir()) / (fresh("faults_launch") + ".yaml");
  const std::string p = source("config/params/");
  std::ofstream(file) << "launch:\n  name: faults\n  namespace: " << ns << "\n  duration: 60\n  plots: false\n  nodes:\n"
                      << "    - {name: sim, executable: snake_sim, params: [" << p << "sim_realtime.yaml, " << p
                      << "sim_sea_snake_actuator.yaml]}\n"
                      << "    - {name: hal, executable: snake_hal, params: [" << p << "hal.yaml]}\n"
                      << "    - {name: controller, executable: snake_controller, params: [" << p << "controller.yaml]"
                      << (respawn_controller ? ", respawn: true, respawn_delay: 0.2" : "") << "}\n";
  return file.string();
}

struct Launch {
  std::string ns = "/" + fresh("faults");
  fs::path out = fs::path(::testing::TempDir()) / fresh("faults_runs");
  std::unique_ptr<ChildProcess> process;
  explicit Launch(bool respawn_controller = false, std::vector<std::string> extra = {}) {
    std::vector<std::string> argv = {built("tools/snake_launch"), write_launch(ns, respawn_controller), "--output",
                                     out.string()};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process = std::make_unique<ChildProcess>(argv);
  }
  bool active() {
    return wait_until([&] { return process->output().find("all active") != std::string::npos; }, milliseconds(60000));
  }
  fs::path run_dir() const { return fs::directory_iterator(out)->path(); }
};

}  // namespace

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
  std::ifstream summary(launch.run_dir() / "summary.json");
  const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"interrupted\": true"), std::string::npos) << text;
}

TEST(ProcessLifetimes, AFailedConfigureLeavesNothingRunning) {
  Launch launch(false, {"-p", "controller:lateral.stiffness:=-1"});
  EXPECT_EQ(launch.process->wait(milliseconds(60000)), 1) << launch.process->output();
  EXPECT_NE(launch.process->output().find("controller failed to configure"), std::string::npos);
  EXPECT_TRUE(processes_with(launch.ns).empty());
}

TEST(ProcessLifetimes, ARespawnedControllerComesBackActiveAndTheGaitResumes) {
  Launch launch(true);
  ASSERT_TRUE(launch.active()) << launch.process->output();
  pid_t controller = -1;
  for (pid_t pid : processes_with(launch.ns)) {
    std::ifstream cmd("/proc/" + std::to_string(pid) + "/cmdline");
    std::string line((std::istreambuf_iterator<char>(cmd)), std::istreambuf_iterator<char>());
    if (line.find("snake_controller") != std::string::npos) controller = pid;
  }
  ASSERT_GT(controller, 0);
  // Let the gait run, then kill the controller outright.
  ASSERT_TRUE(wait_until([&] { return launch.process->output().find("t    2.") != std::string::npos; }, milliseconds(20000)));
  ASSERT_EQ(::kill(controller, SIGKILL), 0);
  ASSERT_TRUE(wait_until([&] { return launch.process->output().find("respawned controller (1)") != std::string::npos; },
                         milliseconds(10000)))
      << launch.process->output();
  const fs::path respawn_log = launch.run_dir() / "logs" / "controller.respawn1.log";
  ASSERT_TRUE(wait_until([&] {
    std::ifstream in(respawn_log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text.find("autostart: active") != std::string::npos;
  }, milliseconds(20000)));
  // Commands flow again: wait two more seconds of run, then end it.
  const auto progress = launch.process->output().size();
  ASSERT_TRUE(wait_until([&] { return launch.process->output().size() > progress + 200; }, milliseconds(20000)));
  launch.process->signal(SIGTERM);
  ASSERT_EQ(launch.process->wait(milliseconds(30000)), 0) << launch.process->output();
  EXPECT_TRUE(processes_with(launch.ns).empty());
  // The recording shows the outage and the recovery: the largest gap between joint commands is
  // the time without a controller, and commands follow it.
  std::ifstream csv(launch.run_dir() / "joint_commands.csv");
  std::string line;
  std::getline(csv, line);
  double previous = -1, gap = 0, gap_end = 0, last = 0;
  while (std::getline(csv, line)) {
    const double t = std::stod(line.substr(0, line.find(',')));
    if (previous >= 0 && t - previous > gap) {
      gap = t - previous;
      gap_end = t;
    }
    previous = last = t;
  }
  EXPECT_GT(gap, 0.2);   // the respawn delay at least
  EXPECT_LT(gap, 10.0);  // bounded recovery (sim time ~ wall time in realtime)
  EXPECT_GT(last, gap_end + 0.5) << "commands did not resume";
  std::printf("controller outage (kill -9 to the first command of the respawned one): %.3f s of sim time\n", gap);
}
