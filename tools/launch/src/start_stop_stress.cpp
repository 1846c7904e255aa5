#include "snake_dc/launch/start_stop_stress.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "snake_dc/launch/lifecycle_driver.hpp"
#include "snake_dc/launch/node_supervisor.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/dds_participant.hpp"

namespace snake_dc::launch {

namespace {

using Clock = std::chrono::steady_clock;

}  // namespace

std::string proc_file(int pid, const std::string& file) {
  const std::string path = "/proc/" + std::to_string(pid) + "/" + file;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {};
  std::string text;
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n < 0) text.clear();  // gone while read
      break;
    }
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fd);
  return text;
}

std::vector<int> processes_with_argument(const std::string& argument) {
  const std::string needle = std::string(1, '\0') + argument + std::string(1, '\0');
  std::vector<int> out;
  std::error_code ec;  // a process that ends while the folder is read is skipped, not thrown
  for (auto it = std::filesystem::directory_iterator("/proc", ec); !ec && it != std::filesystem::directory_iterator();
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos || std::stoi(name) == ::getpid()) continue;
    const int pid = std::stoi(name);
    const std::string line = std::string(1, '\0') + proc_file(pid, "cmdline");
    if (line.find(needle) == std::string::npos) continue;
    const std::string text = proc_file(pid, "stat");
    const auto close = text.rfind(')');
    if (close != std::string::npos && close + 2 < text.size() && text[close + 2] == 'Z') continue;
    out.push_back(std::stoi(name));
  }
  return out;
}

StressReport stress_nodes(const LaunchSpec& spec, int cycles, const std::string& log_dir) {
  using runtime::Transition;
  StressReport report;
  runtime::DdsParticipant participant(spec.ns + "/lifecycle_stress");
  // One pool for every cycle: the participant above outlives them all (participant_ids.hpp).
  const auto ids = std::make_shared<ParticipantIds>(runtime::kParticipantIdsPerProcess);
  for (int cycle = 1; cycle <= cycles; ++cycle) {
    const std::string dir = log_dir + "/cycle" + std::to_string(cycle);
    std::filesystem::create_directories(dir);
    NodeSupervisor supervisor(spec, dir, nullptr, ids);
    auto& nodes = supervisor.nodes();
    LifecycleDriver driver(participant, spec.ns, nodes);
    auto request = [&](std::size_t i, Transition t) {
      ++report.transitions;
      const auto start = Clock::now();
      const bool ok = driver.transition(i, t);
      const double took = std::chrono::duration<double>(Clock::now() - start).count();
      const std::string what = nodes[i].spec.name + " " + runtime::label(t) + ", cycle " + std::to_string(cycle);
      if (took > report.slowest_s) {
        report.slowest_s = took;
        report.slowest = what;
      }
      if (!ok) report.problems.push_back(what + ": " + (driver.problem().empty() ? "failed" : driver.problem()));
      return ok;
    };
    bool up = true;
    for (std::size_t i = 0; i < nodes.size() && up; ++i) up = request(i, Transition::kConfigure);
    for (std::size_t i = nodes.size(); i-- > 0 && up;) up = request(i, Transition::kActivate);
    if (up) {
      for (std::size_t i = 0; i < nodes.size(); ++i) request(i, Transition::kDeactivate);
      for (std::size_t i = 0; i < nodes.size(); ++i) request(i, Transition::kCleanup);
      for (std::size_t i = 0; i < nodes.size(); ++i) request(i, Transition::kUnconfiguredShutdown);
    }
    for (std::size_t i = 0; i < nodes.size(); ++i) {
      const RunningNode& n = nodes[i];
      if (n.pid <= 0) continue;
      if (const auto ended = runtime::child_ended(n.pid)) {
        report.problems.push_back(n.spec.name + " " + *ended + " before its SIGTERM, cycle " + std::to_string(cycle));
        supervisor.terminate(i);  // reaps it
        continue;
      }
      const auto status = supervisor.terminate(i);
      if (!status)
        report.problems.push_back(n.spec.name + " did not end within 5 s of SIGTERM, cycle " + std::to_string(cycle));
      else if (!WIFEXITED(*status) || WEXITSTATUS(*status) != 0)
        report.problems.push_back(n.spec.name + " ended " + runtime::describe_wait_status(*status) + ", cycle " +
                                  std::to_string(cycle) + " (log: " + n.log + ")");
    }
    if (!processes_with_argument(spec.ns).empty())
      report.problems.push_back("processes left under " + spec.ns + " after cycle " + std::to_string(cycle));
    ++report.cycles;
  }
  return report;
}

StressReport stress_launcher(const std::string& snake_launch, const std::vector<std::string>& launch_args,
                             const std::string& ns, int cycles, const std::string& log_dir) {
  StressReport report;
  for (int cycle = 1; cycle <= cycles; ++cycle) {
    std::vector<std::string> argv = {snake_launch};
    argv.insert(argv.end(), launch_args.begin(), launch_args.end());
    argv.insert(argv.end(), {"--duration", "1", "--no-bag", "--no-video", "--no-plots", "--output", log_dir});
    const std::string log = log_dir + "/snake_launch" + std::to_string(cycle) + ".log";
    const auto start = Clock::now();
    const pid_t pid = runtime::spawn_process(argv, log);
    const std::optional<int> ended = runtime::wait_process_for(pid, std::chrono::seconds(120));
    const double took = std::chrono::duration<double>(Clock::now() - start).count();
    ++report.transitions;
    if (took > report.slowest_s) {
      report.slowest_s = took;
      report.slowest = "snake_launch up and down, cycle " + std::to_string(cycle);
    }
    if (!ended) {
      kill(pid, SIGKILL);
      runtime::wait_process(pid);
      report.problems.push_back("snake_launch hung (120 s), cycle " + std::to_string(cycle) + " (log: " + log + ")");
    } else if (!WIFEXITED(*ended) || WEXITSTATUS(*ended) != 0) {
      report.problems.push_back("snake_launch " + runtime::describe_wait_status(*ended) + ", cycle " +
                                std::to_string(cycle) + " (log: " + log + ")");
    }
    if (!processes_with_argument(ns).empty())
      report.problems.push_back("processes left under " + ns + " after cycle " + std::to_string(cycle));
    ++report.cycles;
  }
  return report;
}

}  // namespace snake_dc::launch
