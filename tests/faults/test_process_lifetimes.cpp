// However a launch ends, no process it started outlives it; a node with respawn comes back
// through the lifecycle (autostart) without restarting the others. Realtime runs through
// snake_launch and the real component processes, on loopback.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "../helpers/test_support.hpp"

namespace fs = std::filesystem;
using snake_dc::test::built;
using snake_dc::test::ChildProcess;
using snake_dc::test::fresh;
using snake_dc::test::source;
using snake_dc::test::wait_until;
using std::chrono::milliseconds;

namespace {

/// Live (not zombie) processes with `argument` as one whole argument of their command line.
std::vector<pid_t> processes_with(const std::string& argument) {
  const std::string needle = std::string(1, '\0') + argument + std::string(1, '\0');
  std::vector<pid_t> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream cmd(e.path() / "cmdline");
    const std::string line = std::string(1, '\0') +
                             std::string((std::istreambuf_iterator<char>(cmd)), std::istreambuf_iterator<char>());
    if (line.find(needle) == std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    const auto close = text.rfind(')');
    if (close != std::string::npos && close + 2 < text.size() && text[close + 2] == 'Z') continue;
    out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

/// The pid of the live process running `executable` under namespace `ns`, or -1.
pid_t pid_of(const std::string& ns, const std::string& executable) {
  for (pid_t pid : processes_with(ns)) {
    std::ifstream cmd("/proc/" + std::to_string(pid) + "/cmdline");
    std::string line((std::istreambuf_iterator<char>(cmd)), std::istreambuf_iterator<char>());
    if (line.find(executable) != std::string::npos) return pid;
  }
  return -1;
}

/// Column `column` (0-based) of every row of a CSV file, as numbers.
std::vector<double> csv_column(const fs::path& file, std::size_t column) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (std::size_t i = 0; i <= column && std::getline(row, cell, ','); ++i) {
    }
    out.push_back(std::stod(cell));
  }
  return out;
}

/// The largest gap between consecutive values, and where it ends.
std::pair<double, double> largest_gap(const std::vector<double>& t) {
  double gap = 0, end = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] - t[i - 1] > gap) {
      gap = t[i] - t[i - 1];
      end = t[i];
    }
  return {gap, end};
}

/// summary.json, read by an independent JSON reader.
nlohmann::json summary_of(const fs::path& run) {
  std::ifstream in(run / "summary.json");
  return nlohmann::json::parse(in);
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
  EXPECT_EQ(summary_of(launch.run_dir())["interrupted"], true);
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
  ASSERT_TRUE(wait_until([&] { return (controller = pid_of(launch.ns, "snake_controller")) > 0; }, milliseconds(5000)));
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
  const auto stamps = csv_column(launch.run_dir() / "joint_commands.csv", 0);
  ASSERT_FALSE(stamps.empty());
  const auto [gap, gap_end] = largest_gap(stamps);
  const double last = stamps.back();
  EXPECT_GT(gap, 0.2);   // the respawn delay at least
  EXPECT_LT(gap, 10.0);  // bounded recovery (sim time ~ wall time in realtime)
  EXPECT_GT(last, gap_end + 0.5) << "commands did not resume";
  std::printf("controller outage (kill -9 to the first command of the respawned one): %.3f s of sim time\n", gap);
}

namespace {

/// Runs a realtime launch, stops `executable` with SIGSTOP for `stop_s` seconds of wall time
/// after the gait has run 2 s, continues it, lets the run go on and ends it; returns the run folder.
fs::path stopped_for(const std::string& executable, double stop_s) {
  Launch launch;
  EXPECT_TRUE(launch.active()) << launch.process->output();
  pid_t pid = -1;
  if (!wait_until([&] { return (pid = pid_of(launch.ns, executable)) > 0; }, milliseconds(5000))) {
    ADD_FAILURE() << "no process runs " << executable;
    return {};  // never signal pid -1: that is every process
  }
  EXPECT_TRUE(wait_until([&] { return launch.process->output().find("t    2.") != std::string::npos; }, milliseconds(20000)));
  ::kill(pid, SIGSTOP);
  std::this_thread::sleep_for(std::chrono::duration<double>(stop_s));  // the fault's length, not a wait
  ::kill(pid, SIGCONT);
  EXPECT_TRUE(wait_until([&] { return launch.process->output().find("t    6.") != std::string::npos; }, milliseconds(20000)))
      << launch.process->output();
  launch.process->signal(SIGTERM);
  EXPECT_EQ(launch.process->wait(milliseconds(30000)), 0) << launch.process->output();
  EXPECT_TRUE(processes_with(launch.ns).empty());
  return launch.run_dir();
}


}  // namespace

TEST(ProcessLifetimes, AStoppedControllerGetsHoldsThenTheGaitResumes) {
  const fs::path run = stopped_for("snake_controller", 1.0);
  // The modules' view: the HAL answered the feedback it got no command for with hold
  // (command_lifetime 0.1 s), about one hold per 5 ms feedback of the 1 s stop.
  const double holds = summary_of(run)["rejected"]["hal_stale_holds"].get<double>();
  EXPECT_GT(holds, 100.0);
  EXPECT_LT(holds, 400.0);
  // Commands resumed: the controller answers states stamped well after the stop (it was stopped
  // at t ~ 2 s of sim time and the run went on past 6 s). Command stamps are those of the states
  // they answer, and the controller catches up on queued states, so stamp gaps do not show the
  // outage; the holds do.
  const auto stamps = csv_column(run / "joint_commands.csv", 0);
  ASSERT_FALSE(stamps.empty());
  EXPECT_GT(stamps.back(), 5.0) << "commands did not resume";
  // Whatever reached the modules stayed finite and within the joint limits.
  for (std::size_t q = 1; q <= 16; ++q)
    for (double v : csv_column(run / "joint_states.csv", q)) ASSERT_TRUE(std::isfinite(v) && std::abs(v) <= 1.6) << v;
  std::printf("controller stopped 1.0 s: %g feedbacks answered with hold\n", holds);
}

TEST(ProcessLifetimes, AStoppedHalMakesTheControllerHoldThenItResumes) {
  const fs::path run = stopped_for("snake_hal", 1.0);
  // The controller saw no joint state for state_timeout and reported holding (column "holding").
  const auto holding = csv_column(run / "controller_state.csv", 2);
  EXPECT_NE(std::find(holding.begin(), holding.end(), 1.0), holding.end()) << "no holding report";
  const auto stamps = csv_column(run / "joint_states.csv", 0);
  ASSERT_FALSE(stamps.empty());
  EXPECT_GT(stamps.back(), 5.0) << "joint states did not resume";
  const auto commands = csv_column(run / "joint_commands.csv", 0);
  ASSERT_FALSE(commands.empty());
  EXPECT_GT(commands.back(), 5.0) << "commands did not resume";
  // The controller's stepping resumed: the last controller state is not a holding one.
  EXPECT_EQ(holding.back(), 0.0);
}
