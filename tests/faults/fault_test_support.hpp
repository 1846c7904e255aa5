#pragma once
// What the fault tests share: finding the components a launch started, reading its recording,
// and a realtime launch of the three components under a namespace of its own.

#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "../helpers/test_support.hpp"
#include "snake_dc/launch/start_stop_stress.hpp"

namespace snake_dc::test::faults {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

/// Live (not zombie) processes with `argument` as one whole argument of their command line (the
/// launch library's, which snake_lifecycle_stress uses too).
inline std::vector<pid_t> processes_with(const std::string& argument) {
  const std::vector<int> found = launch::processes_with_argument(argument);
  return {found.begin(), found.end()};
}

/// The pid of the live process running `executable` under namespace `ns`, or -1.
inline pid_t pid_of(const std::string& ns, const std::string& executable) {
  for (pid_t pid : processes_with(ns))
    if (launch::proc_file(pid, "cmdline").find(executable) != std::string::npos) return pid;
  return -1;
}

/// Waits up to 5 s for the process running `executable` under namespace `ns`; its pid, or -1
/// (never signal -1: that is every process).
inline pid_t wait_for_pid(const std::string& ns, const std::string& executable) {
  pid_t pid = -1;
  wait_until([&] { return (pid = pid_of(ns, executable)) > 0; }, milliseconds(5000));
  return pid;
}

/// Column `column` (0-based) of every row of a CSV file, as numbers.
inline std::vector<double> csv_column(const fs::path& file, std::size_t column) {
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
inline std::pair<double, double> largest_gap(const std::vector<double>& t) {
  double gap = 0, end = 0;
  for (std::size_t i = 1; i < t.size(); ++i)
    if (t[i] - t[i - 1] > gap) {
      gap = t[i] - t[i - 1];
      end = t[i];
    }
  return {gap, end};
}

/// The sim time of snake_launch's last status line ("  t    1.98 s | RTF ..."), or -1.
inline double last_sim_time(const std::string& output) {
  const auto at = output.rfind("  t ");
  if (at == std::string::npos) return -1.0;
  try {
    return std::stod(output.substr(at + 4, 12));
  } catch (const std::exception&) {
    return -1.0;
  }
}

/// Waits until the run's status line shows at least `t` s of sim time (the line comes once a
/// second of wall time, so a given value may be skipped).
inline bool reached(ChildProcess& launch, double t, milliseconds timeout = milliseconds(20000)) {
  return wait_until([&] { return last_sim_time(launch.output()) >= t; }, timeout);
}

/// summary.json, read by an independent JSON reader.
inline nlohmann::json summary_of(const fs::path& run) {
  std::ifstream in(run / "summary.json");
  return nlohmann::json::parse(in);
}

/// A realtime launch of the three components under namespace `ns`; the nodes named in `respawn`
/// respawn (and are re-activated after a fault) after `respawn_delay` s.
inline std::string write_launch(const std::string& ns, const std::set<std::string>& respawn, double respawn_delay) {
  const fs::path file = fs::path(::testing::TempDir()) / (fresh("faults_launch") + ".yaml");
  const std::string p = source("config/params/");
  auto policy = [&](const std::string& node) {
    return respawn.count(node) ? ", respawn: true, respawn_delay: " + std::to_string(respawn_delay) : std::string();
  };
  std::ofstream(file) << "launch:\n  name: faults\n  namespace: " << ns
                      << "\n  duration: 60\n  plots: false\n  nodes:\n"
                      << "    - {name: sim, executable: snake_sim, params: [" << p << "sim_realtime.yaml, " << p
                      << "sim_sea_snake_actuator.yaml]" << policy("sim") << "}\n"
                      << "    - {name: hal, executable: snake_hal, params: [" << p << "hal.yaml]" << policy("hal")
                      << "}\n"
                      << "    - {name: controller, executable: snake_controller, params: [" << p << "controller.yaml]"
                      << policy("controller") << "}\n";
  return file.string();
}

/// The HAL's module timeout in these launches, s of wall time: as under a lockstep simulator
/// (hal_lockstep.yaml). On a shared, loaded test host the simulated bus can stall for the real
/// robot's 0.5 s (hal.yaml) while a respawned component starts, and the HAL's fault then ended a
/// test about something else (beside the demo: a respawned controller, RTF 0.68). 2 s still
/// catches a bus that is really gone (the stopped-simulator tests).
inline constexpr double kModuleTimeout = 2.0;

struct Launch {
  std::string ns = "/" + fresh("faults");
  fs::path out = fresh_dir("faults_runs");
  std::unique_ptr<ChildProcess> process;
  explicit Launch(const std::set<std::string>& respawn = {}, std::vector<std::string> extra = {},
                  double respawn_delay = 0.2) {
    std::vector<std::string> argv = {built("snake_launch"),
                                     write_launch(ns, respawn, respawn_delay),
                                     "--output",
                                     out.string(),
                                     "-p",
                                     "hal:module_timeout:=" + std::to_string(kModuleTimeout)};
    argv.insert(argv.end(), extra.begin(), extra.end());
    process = std::make_unique<ChildProcess>(argv);
  }
  bool active() {
    return wait_until([&] { return process->output().find("all active") != std::string::npos; }, milliseconds(60000));
  }
  fs::path run_dir() const { return fs::directory_iterator(out)->path(); }
};

/// Seconds since the Unix epoch (the clock of transitions.csv).
inline double unix_now() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// Once the run has reached `after` s of sim time, kills (SIGKILL) the process running
/// `executable` and waits until the launcher says it respawned `node`: the kill's Unix time, or
/// nullopt after adding the failure.
inline std::optional<double> kill_until_respawned(Launch& launch, const std::string& executable,
                                                  const std::string& node, double after) {
  const pid_t pid = wait_for_pid(launch.ns, executable);
  if (pid <= 0) {
    ADD_FAILURE() << "no process runs " << executable;  // never signal -1: that is every process
    return std::nullopt;
  }
  if (!reached(*launch.process, after)) {
    ADD_FAILURE() << "the run did not reach " << after << " s\n" << launch.process->output();
    return std::nullopt;
  }
  const double killed_at = unix_now();
  if (::kill(pid, SIGKILL) != 0) {
    ADD_FAILURE() << "cannot kill " << executable << " (" << pid << ")";
    return std::nullopt;
  }
  const std::string line = "respawned " + node + " (1)";
  if (!wait_until([&] { return launch.process->output().find(line) != std::string::npos; }, milliseconds(20000))) {
    ADD_FAILURE() << "no '" << line << "'\n" << launch.process->output();
    return std::nullopt;
  }
  return killed_at;
}

/// Waits until the launcher says it heard the respawned `node` reach active (its own autostart).
inline bool heard_active_again(Launch& launch, const std::string& node) {
  const std::string line = "snake_launch: " + node + " active again (respawn 1)";
  return wait_until([&] { return launch.process->output().find(line) != std::string::npos; }, milliseconds(60000));
}

}  // namespace snake_dc::test::faults
