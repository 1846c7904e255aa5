// snake_launch: brings up the simulator, HAL and controller, drives their lifecycles, records the
// run and summarises it.
//   snake_launch LAUNCH.yaml [--duration S] [--single-process] [--output DIR] [--no-plots]
//                [--namespace NS] [-p NODE:key:=value]...   (--help lists them)
// Nodes are configured in file order and activated in reverse (controller, HAL, simulator), so
// physics starts only when everything listens. Ctrl-C or the end of --duration (sim time)
// deactivates and shuts everything down. A node that fails to configure stops the launch with
// its error. A node whose process dies, or that faults while running (enters error processing),
// ends the run with exit 1 unless it has respawn: true (a new process with --autostart; a
// faulted node driven back through configure and activate after respawn_delay, retried).
// Output: runs/<timestamp>/ with params/, logs/, *.csv (transitions.csv: every lifecycle
// event heard, with its wall time), summary.json and plots.
// The program is launch::LaunchSession (the run) and launch_options (the command line); this
// file parses, builds and runs.
#include <atomic>
#include <iostream>
#include <thread>

#include "snake_dc/launch/launch_options.hpp"
#include "snake_dc/launch/launch_session.hpp"
#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/runtime/component_main.hpp"

using namespace snake_dc;

int main(int argc, char** argv) {
  runtime::block_termination_signals();
  launch::LaunchOptions options;
  CLI::App app(
      "Brings up the launch file's components, drives their lifecycles, records the run "
      "(CSV, summary.json, plots) and shuts them down at the end of --duration or on Ctrl-C.",
      "snake_launch");
  launch::add_launch_options(app, options);
  if (auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  std::unique_ptr<launch::LaunchSession> session;
  try {
    session = std::make_unique<launch::LaunchSession>(launch::resolve_launch(options), options);
  } catch (const launch::LaunchUsageError& e) {
    std::cerr << "snake_launch: " << e.what() << "\n" << runtime::usage_line(app) << "\n";
    return runtime::kUsageExitCode;
  } catch (const std::exception& e) {
    std::cerr << "snake_launch: " << e.what() << std::endl;
    return 1;
  }
  // Signals: a watcher thread turns SIGINT/SIGTERM into a stop request (an orderly end); a second
  // one escalates: every component killed at once, exit 130.
  static std::atomic<bool> stop{false};
  launch::LaunchSession* running = session.get();
  std::thread([running] {
    runtime::wait_for_termination_signal();
    stop = true;
    runtime::wait_for_termination_signal();
    std::cerr << "\nsnake_launch: second interrupt: killing every component now" << std::endl;
    running->kill_all_now();
    std::_Exit(130);
  }).detach();
  return session->run(stop);
}
