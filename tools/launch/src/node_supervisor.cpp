#include "snake_dc/launch/node_supervisor.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "snake_dc/launch/component_executables.hpp"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/shared_memory_leftovers.hpp"

namespace snake_dc::launch {

namespace {

std::vector<std::string> process_arguments(const std::string& exe, const NodeSpec& n, const std::string& ns) {
  std::vector<std::string> args = {exe, "--name", n.name, "--namespace", ns};
  // coreutils' nice execs the component: the pid stays the component's.
  if (n.nice > 0) args.insert(args.begin(), {"/usr/bin/nice", "-n", std::to_string(n.nice)});
  for (const auto& p : n.params) args.insert(args.end(), {"--params-file", p});
  for (const auto& o : n.overrides) args.insert(args.end(), {"-p", o});
  return args;
}

/// Reaps `pid` (sent SIGTERM): waits up to 5 s, then SIGKILLs it. Its waitpid() status, and
/// whether it had to be killed.
std::pair<int, bool> reap_after_sigterm(pid_t pid) {
  if (const auto status = runtime::wait_process_for(pid, std::chrono::seconds(5))) return {*status, false};
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  return {status, true};
}

}  // namespace

NodeSupervisor::NodeSupervisor(const LaunchSpec& spec, const std::string& log_dir, const LocalNodeFactory& factory,
                               std::shared_ptr<ParticipantIds> ids)
    : ns_(spec.ns),
      log_dir_(log_dir),
      ids_(ids ? std::move(ids) : std::make_shared<ParticipantIds>(runtime::kParticipantIdsPerProcess)) {
  try {
    for (const auto& n : spec.nodes) {
      RunningNode r;
      r.spec = n;
      runtime::LifecycleNode::Options options{n.name, spec.ns, n.params, n.overrides};
      if (spec.single_process) {
        r.local = factory ? factory(n, options) : nullptr;
        if (!r.local) throw std::runtime_error("single_process: cannot run '" + n.executable + "' in-process");
      } else {
        const std::string exe = find_component_executable(n.executable);
        if (exe.empty()) throw std::runtime_error("node '" + n.name + "': executable '" + n.executable + "' not found");
        r.log = (std::filesystem::path(log_dir) / (n.name + ".log")).string();
        start(r, process_arguments(exe, n, spec.ns));
        if (r.pid < 0) throw std::runtime_error("node '" + n.name + "': cannot start " + exe);
      }
      nodes_.push_back(std::move(r));
    }
  } catch (...) {
    stop_all();
    throw;
  }
}

NodeSupervisor::~NodeSupervisor() { stop_all(); }

const RunningNode* NodeSupervisor::exited() {
  for (auto& n : nodes_) {
    int status = 0;
    if (n.pid > 0 && waitpid(n.pid, &status, WNOHANG) == n.pid) {
      reaped(n, status);
      return &n;
    }
  }
  return nullptr;
}

bool NodeSupervisor::respawn(std::size_t index) {
  RunningNode& n = nodes_.at(index);
  if (n.local || n.pid > 0) return false;
  const std::string exe = find_component_executable(n.spec.executable);
  auto args = process_arguments(exe, n.spec, ns_);
  args.push_back("--autostart");
  ++n.respawns;
  n.log = (std::filesystem::path(log_dir_) / (n.spec.name + ".respawn" + std::to_string(n.respawns) + ".log")).string();
  start(n, args);
  return n.pid > 0;
}

std::optional<int> NodeSupervisor::terminate(std::size_t index) {
  RunningNode& n = nodes_.at(index);
  if (n.pid <= 0) return std::nullopt;
  kill(n.pid, SIGTERM);
  const auto [status, killed] = reap_after_sigterm(n.pid);
  reaped(n, status);
  return killed ? std::nullopt : std::optional<int>(status);
}

void NodeSupervisor::start(RunningNode& n, const std::vector<std::string>& args) {
  n.participant_id = ids_->take();
  std::vector<std::string> environment;
  if (n.participant_id >= 0)
    environment.push_back(std::string(runtime::kParticipantIdVariable) + "=" + std::to_string(n.participant_id));
  n.pid = runtime::spawn_process(args, n.log, -1, environment);
  if (n.pid < 0) reaped(n, 0);
}

void NodeSupervisor::reaped(RunningNode& n, int status) {
  const bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  n.pid = -1;
  n.exit_status = status;
  ids_->release(n.participant_id, clean);
  n.participant_id = -1;
  // Fast DDS removes a participant's segments only when it is destroyed: a crash's stay for good.
  if (!clean) runtime::remove_shared_memory_leftovers();
}

std::string NodeSupervisor::errors_of(const RunningNode& n) {
  if (n.local) return n.local->last_error();
  std::ifstream in(n.log);
  std::string line, errors;
  while (std::getline(in, line))
    if (line.find("[ERROR]") != std::string::npos) errors += line.substr(line.find("]: ") + 3) + "\n";
  return errors.empty() ? std::string("(see ") + n.log + ")" : errors;
}

void NodeSupervisor::kill_node(std::size_t index) {
  RunningNode& n = nodes_.at(index);
  if (n.pid <= 0) return;
  kill(n.pid, SIGKILL);
  int status = 0;
  waitpid(n.pid, &status, 0);
  reaped(n, status);
}

void NodeSupervisor::kill_all_now() const {
  for (const auto& n : nodes_)
    if (const pid_t pid = n.pid; pid > 0) kill(pid, SIGKILL);
}

void NodeSupervisor::stop_all() {
  for (auto it = nodes_.rbegin(); it != nodes_.rend(); ++it) {
    if (it->local)
      it->local->stop();
    else if (it->pid > 0)
      kill(it->pid, SIGTERM);
  }
  for (auto& n : nodes_) {
    if (n.pid <= 0) continue;
    const auto [status, killed] = reap_after_sigterm(n.pid);
    if (killed) std::cerr << "snake_launch: " << n.spec.name << " did not stop within 5 s: killed" << std::endl;
    reaped(n, status);
  }
  for (auto& n : nodes_) n.local.reset();
}

}  // namespace snake_dc::launch
