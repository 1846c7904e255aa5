// A component killed or stopped in a realtime run: who notices, after how long, what the modules
// get meanwhile, and how the run recovers (respawn, re-activation) without restarting the others.
// Realtime runs through snake_launch and the real component processes, on loopback.
#include <functional>
#include <optional>
#include <thread>

#include "fault_test_support.hpp"

using namespace snake_dc::test;
using namespace snake_dc::test::faults;

TEST(ComponentFaults, ARespawnedControllerComesBackActiveAndTheGaitResumes) {
  Launch launch({"controller"});
  ASSERT_TRUE(launch.active()) << launch.process->output();
  // Let the gait run, then kill the controller outright.
  ASSERT_TRUE(kill_until_respawned(launch, "snake_controller", "controller", 2.0));
  const fs::path respawn_log = launch.run_dir() / "logs" / "controller.respawn1.log";
  ASSERT_TRUE(wait_until(
      [&] {
        std::ifstream in(respawn_log);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        return text.find("autostart: active") != std::string::npos;
      },
      milliseconds(20000)));
  // The launcher hears it back; then two more seconds of sim time, and the run ends.
  ASSERT_TRUE(heard_active_again(launch, "controller")) << launch.process->output();
  ASSERT_TRUE(reached(*launch.process, last_sim_time(launch.process->output()) + 2.0)) << launch.process->output();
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

/// A run in which one component was stopped: its folder and when (Unix time) it was stopped and continued.
struct StoppedRun {
  fs::path dir;
  double stopped_at = 0.0, continued_at = 0.0;
  std::string output;
};

/// Runs a realtime launch, stops `executable` with SIGSTOP for `stop_s` seconds of wall time
/// after the gait has run 2 s, continues it, lets the run go on to 6 s of sim time (and then
/// `after` more, when given) and ends it.
StoppedRun stopped_for(const std::string& executable, double stop_s, const std::set<std::string>& respawn = {},
                       const std::function<bool(ChildProcess&)>& after = {}) {
  Launch launch(respawn);
  StoppedRun run;
  EXPECT_TRUE(launch.active()) << launch.process->output();
  const pid_t pid = wait_for_pid(launch.ns, executable);
  if (pid <= 0) {
    ADD_FAILURE() << "no process runs " << executable;
    return run;  // never signal pid -1: that is every process
  }
  EXPECT_TRUE(reached(*launch.process, 2.0)) << launch.process->output();
  run.stopped_at = unix_now();
  ::kill(pid, SIGSTOP);
  std::this_thread::sleep_for(std::chrono::duration<double>(stop_s));  // the fault's length, not a wait
  run.continued_at = unix_now();
  ::kill(pid, SIGCONT);
  EXPECT_TRUE(reached(*launch.process, 6.0)) << launch.process->output();
  if (after) {
    EXPECT_TRUE(after(*launch.process)) << launch.process->output();
  }
  launch.process->signal(SIGTERM);
  EXPECT_EQ(launch.process->wait(milliseconds(30000)), 0) << launch.process->output();
  EXPECT_TRUE(processes_with(launch.ns).empty());
  run.dir = launch.run_dir();
  run.output = launch.process->output();
  return run;
}

/// One row of transitions.csv.
struct TransitionRow {
  double unix_time_s = 0.0;  // when snake_launch heard it
  std::string node, transition, start, goal;
  double sent_unix_time_s = 0.0;  // when the node sent it
};

std::vector<TransitionRow> transitions_of(const fs::path& run) {
  std::ifstream in(run / "transitions.csv");
  std::string line;
  std::getline(in, line);  // header
  std::vector<TransitionRow> rows;
  while (std::getline(in, line)) {
    std::stringstream cells(line);
    TransitionRow r;
    std::string t;
    std::getline(cells, t, ',');
    r.unix_time_s = std::stod(t);
    std::getline(cells, r.node, ',');
    std::getline(cells, r.transition, ',');
    std::getline(cells, r.start, ',');
    std::getline(cells, r.goal, ',');
    std::getline(cells, t, ',');
    r.sent_unix_time_s = std::stod(t);
    rows.push_back(r);
  }
  return rows;
}

/// The first row of `node` reaching `goal` at or after `since` (Unix time), if any.
std::optional<TransitionRow> first_reaching(const std::vector<TransitionRow>& rows, const std::string& node,
                                            const std::string& goal, double since) {
  for (const auto& r : rows)
    if (r.node == node && r.goal == goal && r.unix_time_s >= since) return r;
  return std::nullopt;
}

/// The Unix time of the first line of component log `file` ("[INFO] [1797854582.02] [...]: text")
/// that holds `text`, if any.
std::optional<double> log_stamp(const fs::path& file, const std::string& text) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.find(text) != std::string::npos) {
      const auto open = line.find("] [");
      if (open == std::string::npos) return std::nullopt;
      return std::stod(line.substr(open + 3));
    }
  return std::nullopt;
}

}  // namespace

TEST(ComponentFaults, AKilledHalIsRespawnedTheModulesHoldMeanwhileAndTheGaitResumes) {
  const double respawn_delay = 2.0;  // long enough an outage to see the modules' command lifetime end
  Launch launch({"hal"}, {}, respawn_delay);
  ASSERT_TRUE(launch.active()) << launch.process->output();
  const auto killed = kill_until_respawned(launch, "snake_hal", "hal", 2.0);
  ASSERT_TRUE(killed);
  const double killed_at = *killed;
  // Then until the launcher hears the new HAL active (its own autostart), and 3 s of sim time more.
  ASSERT_TRUE(heard_active_again(launch, "hal")) << launch.process->output();
  const double respawned_at = last_sim_time(launch.process->output());
  ASSERT_TRUE(reached(*launch.process, respawned_at + 3.0)) << launch.process->output();
  launch.process->signal(SIGTERM);
  ASSERT_EQ(launch.process->wait(milliseconds(30000)), 0) << launch.process->output();
  EXPECT_TRUE(processes_with(launch.ns).empty());
  const fs::path run = launch.run_dir();
  // The outage in wall time: the launcher waited respawn_delay, then the new HAL activated itself
  // (autostart: its own log's stamp).
  const auto back = log_stamp(run / "logs" / "hal.respawn1.log", "autostart: active");
  ASSERT_TRUE(back) << "the respawned HAL never became active\n" << launch.process->output();
  // transitions.csv has the respawned HAL's own configure and activate, made before the launcher's
  // monitor matched its new writer (they come as that writer's transient-local history), sent
  // when its log says.
  const auto transitions = transitions_of(run);
  const auto configured = first_reaching(transitions, "hal", "inactive", killed_at);
  const auto activated = first_reaching(transitions, "hal", "active", killed_at);
  ASSERT_TRUE(configured && activated) << "the respawned HAL's transitions are not in transitions.csv\n"
                                       << launch.process->output();
  EXPECT_EQ(configured->start, "configuring");
  EXPECT_EQ(activated->start, "activating");
  EXPECT_LE(configured->sent_unix_time_s, activated->sent_unix_time_s);
  EXPECT_NEAR(activated->sent_unix_time_s, *back, 0.05) << "sent when its log says it became active";
  const double outage = *back - killed_at;
  EXPECT_GT(outage, respawn_delay);
  EXPECT_LT(outage, respawn_delay + 10.0);
  // The same outage in sim time: the largest gap between joint states. The realtime simulator
  // keeps the wall clock's pace only on a machine with a core to spare (beside other work the
  // outage spans less sim time), so the gap is bounded by the wall-time outage, not equal to it.
  const auto stamps = csv_column(run / "joint_states.csv", 0);
  ASSERT_FALSE(stamps.empty());
  const auto [gap, gap_end] = largest_gap(stamps);
  EXPECT_GT(gap, 0.05);  // ten feedback periods: the states stopped
  EXPECT_LT(gap, outage + 0.5);
  EXPECT_GT(stamps.back(), gap_end + 1.0) << "joint states did not resume";
  // Meanwhile the modules' commands expired (0.25 s of sim time) and they held: the body came to
  // rest. The window ends well before the joint states resume: under load the recorder can miss
  // the new HAL's first joint states, which moves gap_end past the restart.
  const double gap_start = gap_end - gap;
  const double window_start = gap_start + 0.5;  // lifetime, then the body settles
  const double window_end = std::min(gap_end - 0.25, gap_start + respawn_delay);
  const auto t = csv_column(run / "ground_truth.csv", 0);
  const auto vx = csv_column(run / "ground_truth.csv", 4), vy = csv_column(run / "ground_truth.csv", 5);
  double fastest = 0.0;
  int rows = 0;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > window_start && t[i] < window_end) {
      fastest = std::max(fastest, std::hypot(vx[i], vy[i]));
      ++rows;
    }
  if (window_end - window_start > 0.1) {
    EXPECT_GT(rows, 0);
    EXPECT_LT(fastest, 0.002) << "the body kept moving without a HAL (m/s)";
  } else {
    std::printf("the outage spanned %.3f s of sim time (%.3f s of wall time): too short to see the body at rest\n", gap,
                outage);
  }
  // The controller held without states and stepped again after; nobody else was restarted.
  const auto holding = csv_column(run / "controller_state.csv", 2);
  EXPECT_NE(std::find(holding.begin(), holding.end(), 1.0), holding.end()) << "no holding report";
  EXPECT_EQ(holding.back(), 0.0);
  const auto summary = summary_of(run);
  EXPECT_EQ(summary["nodes"]["hal"]["respawns"], 1);
  EXPECT_EQ(summary["nodes"]["controller"]["respawns"], 0);
  EXPECT_EQ(summary["nodes"]["sim"]["respawns"], 0);
  std::printf(
      "HAL killed: active again after %.3f s of wall time, %.3f s of sim time without joint states; body "
      "speed meanwhile <= %.4f m/s\n",
      outage, gap, fastest);
}

// A run stopped at once after a respawn: the new controller configures and activates itself
// after the stop was asked, and the launcher waits to hear it before ending, so transitions.csv
// holds those transitions (without the wait they were lost: the monitor had not matched it).
TEST(ComponentFaults, ARunStoppedRightAfterARespawnStillRecordsTheRespawnedNodesTransitions) {
  Launch launch({"controller"});
  ASSERT_TRUE(launch.active()) << launch.process->output();
  const auto killed = kill_until_respawned(launch, "snake_controller", "controller", 1.0);
  ASSERT_TRUE(killed);
  const double killed_at = *killed;
  launch.process->signal(SIGTERM);  // at once: the new process has not configured itself yet
  ASSERT_EQ(launch.process->wait(milliseconds(30000)), 0) << launch.process->output();
  EXPECT_TRUE(processes_with(launch.ns).empty());
  const auto transitions = transitions_of(launch.run_dir());
  EXPECT_TRUE(first_reaching(transitions, "controller", "inactive", killed_at) &&
              first_reaching(transitions, "controller", "active", killed_at))
      << "the respawned controller's transitions are not in transitions.csv\n"
      << launch.process->output();
  const std::string out = launch.process->output();
  const auto heard = out.find("snake_launch: controller active again (respawn 1)");
  EXPECT_NE(heard, std::string::npos) << out;
  EXPECT_LT(heard, out.find("deactivating")) << "heard before the end deactivated it";
}

TEST(ComponentFaults, AStoppedControllerGetsHoldsThenTheGaitResumes) {
  const StoppedRun stopped = stopped_for("snake_controller", 1.0);
  const fs::path& run = stopped.dir;
  // The modules' view: the HAL answered the feedback it got no command for with hold
  // (command_lifetime 0.1 s), about one hold per 5 ms feedback of the 1 s stop.
  const double holds = summary_of(run)["rejected"]["hal_stale_holds"].get<double>();
  // When it fails: did feedback reach the HAL during the stop (the largest gap between joint
  // states, in sim time), and what did the launcher see?
  const auto [state_gap, state_gap_end] = largest_gap(csv_column(run / "joint_states.csv", 0));
  EXPECT_GT(holds, 100.0) << "largest gap between joint states " << state_gap << " s of sim time, ending at "
                          << state_gap_end << " s\n"
                          << stopped.output;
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

TEST(ComponentFaults, AStoppedHalMakesTheControllerHoldThenItResumes) {
  const fs::path run = stopped_for("snake_hal", 1.0).dir;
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

TEST(ComponentFaults, AStoppedSimulatorFaultsTheHalWhichIsReactivatedWhenTheModulesAnswerAgain) {
  // The simulator stands for the modules: stopped, it sends no feedback. The HAL notices after
  // module_timeout (kModuleTimeout here, 0.5 s in the shipped hal.yaml), sends the modules its
  // safe mode and ends unconfigured; the controller, without joint states, holds. With respawn
  // the launch drives the HAL back through configure (which waits for the modules) and activate,
  // and the gait resumes.
  const StoppedRun run = stopped_for("snake_sim", kModuleTimeout + 1.0, {"hal"}, [](ChildProcess& launch) {
    return wait_until([&] { return launch.output().find("re-activated hal (1)") != std::string::npos; },
                      milliseconds(20000)) &&
           reached(launch, last_sim_time(launch.output()) + 2.0);
  });
  const auto rows = transitions_of(run.dir);
  const auto fault = first_reaching(rows, "hal", "errorprocessing", run.stopped_at);
  ASSERT_TRUE(fault) << "the HAL did not fault\n" << run.output;
  // The HAL's detection is when it sent the fault, not when the launcher read it: beside the demo
  // the launcher once read it 1.008 s late (presumably a lost sample, repaired).
  const double detection = fault->sent_unix_time_s - run.stopped_at;
  const double delivery = fault->unix_time_s - fault->sent_unix_time_s;
  EXPECT_GT(detection, kModuleTimeout - 0.01);  // the last feedback may have left up to a period before the stop
  EXPECT_LT(detection, kModuleTimeout + 0.1)    // + the HAL's 5 ms watchdog tick
      << "the launcher read it " << delivery << " s after it was sent";
  const auto back = first_reaching(rows, "hal", "active", run.continued_at);
  ASSERT_TRUE(back) << "the HAL was not re-activated\n" << run.output;
  const double recovery = back->unix_time_s - run.continued_at;
  EXPECT_LT(recovery, 3.0);
  const auto summary = summary_of(run.dir);
  EXPECT_EQ(summary["nodes"]["hal"]["faults"], 1);
  EXPECT_EQ(summary["nodes"]["hal"]["reactivations"], 1);
  EXPECT_EQ(summary["nodes"]["sim"]["faults"], 0);
  EXPECT_EQ(summary["nodes"]["controller"]["faults"], 0);  // the others were not restarted
  // The controller held while states were missing, and stepped again after.
  const auto holding = csv_column(run.dir / "controller_state.csv", 2);
  EXPECT_NE(std::find(holding.begin(), holding.end(), 1.0), holding.end()) << "no holding report";
  EXPECT_EQ(holding.back(), 0.0);
  // Whatever reached the modules stayed finite and within the joint limits.
  for (std::size_t q = 1; q <= 16; ++q)
    for (double v : csv_column(run.dir / "joint_states.csv", q))
      ASSERT_TRUE(std::isfinite(v) && std::abs(v) <= 1.6) << v;
  std::printf(
      "simulator stopped %.1f s: HAL fault after %.3f s (read by the launcher %.3f s later), HAL active again %.3f s "
      "after the simulator continued\n",
      kModuleTimeout + 1.0, detection, delivery, recovery);
}

TEST(ComponentFaults, AKilledSimulatorWithoutRespawnEndsTheRunNamingIt) {
  Launch launch;
  ASSERT_TRUE(launch.active()) << launch.process->output();
  const pid_t sim = wait_for_pid(launch.ns, "snake_sim");
  ASSERT_GT(sim, 0);
  ASSERT_TRUE(reached(*launch.process, 1.0)) << launch.process->output();
  ASSERT_EQ(::kill(sim, SIGKILL), 0);
  EXPECT_EQ(launch.process->wait(milliseconds(30000)), 1) << launch.process->output();
  EXPECT_NE(launch.process->output().find("snake_launch: sim died while running: killed by signal 9 (SIGKILL)"),
            std::string::npos)
      << launch.process->output();
  EXPECT_TRUE(processes_with(launch.ns).empty());
}

TEST(ComponentFaults, AFaultWithoutRespawnEndsTheRunNamingTheNodeAndItsError) {
  Launch launch;  // no respawn
  ASSERT_TRUE(launch.active()) << launch.process->output();
  const pid_t sim = wait_for_pid(launch.ns, "snake_sim");
  ASSERT_GT(sim, 0);
  ASSERT_TRUE(reached(*launch.process, 1.0)) << launch.process->output();
  ::kill(sim, SIGSTOP);  // the modules go quiet: the HAL faults after module_timeout
  const bool heard = wait_until(
      [&] {
        return launch.process->output().find("snake_launch: hal faulted (error processing)") != std::string::npos;
      },
      milliseconds(10000));
  ::kill(sim, SIGCONT);  // so it can take the launch's SIGTERM
  ASSERT_TRUE(heard) << launch.process->output();
  EXPECT_EQ(launch.process->wait(milliseconds(30000)), 1) << launch.process->output();
  EXPECT_NE(launch.process->output().find("no module feedback for"), std::string::npos) << launch.process->output();
  EXPECT_TRUE(processes_with(launch.ns).empty());
}
