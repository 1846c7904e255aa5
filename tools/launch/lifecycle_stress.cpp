// snake_lifecycle_stress: the start-stop stress (start_stop_stress.hpp) from the command line:
// every node of a launch file through its lifecycle N times in new processes, then snake_launch
// up and down M times, optionally beside a process that keeps a core busy. Exit 1 on any problem.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "snake_dc/launch/launch_options.hpp"
#include "snake_dc/launch/start_stop_stress.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/runtime/config_files.hpp"

using namespace snake_dc;

namespace {
void print(const char* what, const launch::StressReport& r) {
  std::printf("%s: %d cycles, %d transitions, slowest %.3f s (%s), %zu problems\n", what, r.cycles, r.transitions,
              r.slowest_s, r.slowest.empty() ? "-" : r.slowest.c_str(), r.problems.size());
  for (const auto& p : r.problems) std::printf("  %s\n", p.c_str());
}
}  // namespace

int main(int argc, char** argv) {
  launch::LaunchOptions options;
  int cycles = 3, launcher_cycles = 3;
  bool busy = false;
  CLI::App app(
      "Every node of a launch file through configure, activate, deactivate, cleanup and shutdown N times, "
      "then snake_launch up and down M times; counts what went wrong and the slowest transition.",
      "snake_lifecycle_stress");
  app.add_option("launch_file", options.launch_file, "The launch file (a path, or one under config/)")->required();
  app.add_option("--cycles", cycles, "Lifecycle cycles of the nodes")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--launcher-cycles", launcher_cycles, "snake_launch bring-ups and tear-downs")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--busy", busy, "Keep a core busy with a second process meanwhile");
  app.add_option("--viewer", options.viewer_port, "Add the Foxglove bridge on this port");
  app.add_option("--namespace", options.ns, "Namespace of the nodes (default: a fresh one)");
  app.add_option("-p", options.node_overrides, "NODE:key:=value");
  if (auto code = runtime::parse_command_line(app, argc, argv)) return *code;
  if (options.ns.empty()) options.ns = "/lifecycle_stress_" + std::to_string(::getpid());
  launch::ResolvedLaunch resolved;
  try {
    resolved = launch::resolve_launch(options);
  } catch (const std::exception& e) {
    std::cerr << "snake_lifecycle_stress: " << e.what() << std::endl;
    return 2;
  }
  const std::string dir =
      (std::filesystem::temp_directory_path() / ("lifecycle_stress_" + std::to_string(::getpid()))).string();
  std::filesystem::create_directories(dir);
  pid_t burner = -1;
  if (busy) burner = runtime::spawn_process({"/bin/sh", "-c", "while :; do :; done"}, dir + "/busy.log");
  const launch::StressReport nodes = launch::stress_nodes(resolved.spec, cycles, dir + "/nodes");
  std::vector<std::string> args = {resolved.file, "--namespace", options.ns};
  if (options.viewer_port > 0) args.insert(args.end(), {"--viewer", std::to_string(options.viewer_port)});
  for (const auto& o : options.node_overrides) args.insert(args.end(), {"-p", o});
  const launch::StressReport launcher =
      launch::stress_launcher((std::filesystem::path(runtime::executable_dir()) / "snake_launch").string(), args,
                              options.ns, launcher_cycles, dir);
  if (burner > 0) {
    kill(burner, SIGKILL);
    waitpid(burner, nullptr, 0);
  }
  print("nodes", nodes);
  print("snake_launch", launcher);
  std::printf("logs: %s\n", dir.c_str());
  return nodes.problems.empty() && launcher.problems.empty() ? 0 : 1;
}
