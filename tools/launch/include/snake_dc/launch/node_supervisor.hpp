#pragma once
/// The launch's nodes as running things: one child process per node (its log in the run folder),
/// or in-process nodes built by a factory (--single-process), and their orderly end: stopped in
/// reverse order, SIGTERM then SIGKILL after 5 s. Every process gets a DDS participant id of its
/// own (ParticipantIds: never one a crashed process had); after a crash, the shared-memory
/// segments of dead processes are removed (runtime/shared_memory_leftovers.hpp).

#include <sys/types.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "snake_dc/launch/launch_spec.hpp"
#include "snake_dc/launch/participant_ids.hpp"
#include "snake_dc/runtime/lifecycle_node.hpp"

namespace snake_dc::launch {

/// One node of the launch, running.
struct RunningNode {
  NodeSpec spec;
  pid_t pid = -1;                                 ///< child process, or -1
  std::string log;                                ///< its log file (processes)
  std::unique_ptr<runtime::LifecycleNode> local;  ///< in-process node, or null
  int respawns = 0;                               ///< times started again
  int faults = 0;                                 ///< times it entered error processing while running
  int reactivations = 0;                          ///< times driven back to active after a fault
  int exit_status = 0;                            ///< waitpid() status of its last end (exited())
  int participant_id = -1;                        ///< its process's DDS participant id, -1: Fast DDS's pick
};

/// Builds an in-process node for a spec (nullptr: this executable cannot run in-process).
using LocalNodeFactory =
    std::function<std::unique_ptr<runtime::LifecycleNode>(const NodeSpec&, runtime::LifecycleNode::Options)>;

class NodeSupervisor {
 public:
  /// Starts every node of `spec`: in-process with `factory` when spec.single_process, else as
  /// processes of find_component_executable, logging to `log_dir`/<name>.log. Throws
  /// std::runtime_error naming the node that could not start (those started are stopped). `ids`
  /// hands out the processes' participant ids: share one between supervisors that follow each
  /// other beside the same live peers (the stress tool's cycles); null: a pool of its own.
  NodeSupervisor(const LaunchSpec& spec, const std::string& log_dir, const LocalNodeFactory& factory,
                 std::shared_ptr<ParticipantIds> ids = nullptr);
  ~NodeSupervisor();
  NodeSupervisor(const NodeSupervisor&) = delete;
  NodeSupervisor& operator=(const NodeSupervisor&) = delete;

  std::vector<RunningNode>& nodes() { return nodes_; }
  /// A process node that exited on its own, or nullptr (reaps it).
  const RunningNode* exited();
  /// The node's errors: its last_error() in-process, the [ERROR] lines of its log otherwise.
  static std::string errors_of(const RunningNode& node);
  /// Starts process node `index` (which exited) again, with --autostart: it configures and
  /// activates itself, as ROS 2 launch's respawn with a lifecycle autostart. Its log goes to
  /// <name>.respawn<k>.log. False if it could not be started.
  bool respawn(std::size_t index);
  /// Ends process node `index`: SIGTERM, then SIGKILL after 5 s. Its waitpid() status, or
  /// nullopt when it had to be killed. No-op (nullopt) for a node without a process.
  std::optional<int> terminate(std::size_t index);
  /// Stops every node in reverse order (idempotent); a process that ignores SIGTERM for 5 s is killed.
  void stop_all();
  /// Ends process node `index` with SIGKILL now and reaps it: a node abandoned in the middle of a
  /// transition, which cannot take SIGTERM before its callback returns. No-op for others.
  void kill_node(std::size_t index);
  /// SIGKILL to every process node now, from any thread (a second Ctrl-C): no waiting, no
  /// reaping; the caller exits right after. A pid read as another thread reaps it is harmless
  /// here (a reaped pid is not reused within the microseconds between).
  void kill_all_now() const;

 private:
  /// Starts node `n`'s process with `args` and a participant id from ids_.
  void start(RunningNode& n, const std::vector<std::string>& args);
  /// Node `n`'s process ended with waitpid() status `status`: its id back to ids_ and, when it
  /// did not exit 0, the shared-memory segments of dead processes removed.
  void reaped(RunningNode& n, int status);

  std::vector<RunningNode> nodes_;
  std::string ns_, log_dir_;
  std::shared_ptr<ParticipantIds> ids_;
};

}  // namespace snake_dc::launch
