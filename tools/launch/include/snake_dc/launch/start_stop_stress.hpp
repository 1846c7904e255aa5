#pragma once
/// The start-stop stress of issue 46: every node of a launch file through configure, activate,
/// deactivate, cleanup and shutdown, then SIGTERM, cycle after cycle, each cycle in new processes;
/// and snake_launch itself brought up and torn down. Counts what went wrong (a transition
/// refused or unanswered, a process that died or needed SIGKILL, a process left over) and the
/// slowest transition. snake_lifecycle_stress is its command line.

#include <string>
#include <vector>

#include "snake_dc/launch/launch_spec.hpp"

namespace snake_dc::launch {

struct StressReport {
  int cycles = 0;
  int transitions = 0;                ///< requested, all cycles
  double slowest_s = 0.0;             ///< the slowest transition's reply time, s
  std::string slowest;                ///< which ("hal configure, cycle 3")
  std::vector<std::string> problems;  ///< one line each, empty when all went well
};

/// `cycles` times: starts every node of `spec` as a process (logs in `log_dir`), drives each
/// through configure (in order), activate (reverse), deactivate, cleanup and shutdown, then
/// SIGTERM: each must answer and exit within 5 s.
StressReport stress_nodes(const LaunchSpec& spec, int cycles, const std::string& log_dir);

/// `cycles` times: `snake_launch <launch_args> --duration 1`, which must exit 0 within 120 s and
/// leave no process under its namespace (`ns`).
StressReport stress_launcher(const std::string& snake_launch, const std::vector<std::string>& launch_args,
                             const std::string& ns, int cycles, const std::string& log_dir);

/// Live processes (not zombies, not this one) that have `argument` as one whole argument of their
/// command line.
std::vector<int> processes_with_argument(const std::string& argument);

/// /proc/<pid>/<file> whole ("cmdline": the arguments, each ended by NUL), or "" once the process
/// has gone: a read that races its exit fails (ESRCH), which an std::ifstream reports by throwing.
std::string proc_file(int pid, const std::string& file);

}  // namespace snake_dc::launch
