#pragma once
/// What snake_launch hears of its nodes' lifecycles: every <node>/transition_event, written to
/// transitions.csv in the run folder (the wall time it arrived, so fault tests can measure
/// detection times, and the wall time the node sent it: a respawned node's own configure and
/// activate arrive late, as its writer's transient-local history), and the nodes that entered error processing (a
/// component that raises an error while active deactivates into it, then ends unconfigured). Fast DDS delivers on its
/// threads; the launch's loop polls next_fault().

#include <deque>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "snake_dc/launch/node_supervisor.hpp"
#include "snake_dc/runtime/dds_participant.hpp"

namespace snake_dc::launch {

class NodeStateMonitor {
 public:
  /// Subscribes to the transition events of every node of `nodes` (in namespace `ns`) and
  /// writes them to `csv_path` (columns unix_time_s, node, transition, start, goal,
  /// sent_unix_time_s). Throws
  /// std::runtime_error naming the file if it cannot be written.
  NodeStateMonitor(runtime::DdsParticipant& participant, const std::string& ns, const std::vector<RunningNode>& nodes,
                   const std::string& csv_path);
  ~NodeStateMonitor();
  /// The index of a node that entered error processing since the last call, oldest first.
  std::optional<std::size_t> next_fault();
  /// How many transition events arrived from node `index`.
  std::size_t events_from(std::size_t index) const;
  /// Whether node `index` was heard reaching active after its first `events` events (a respawned
  /// node's own autostart, from the events_from() at its respawn).
  bool active_after(std::size_t index, std::size_t events) const;

 private:
  void on_event(std::size_t index, std::uint8_t transition, std::uint8_t start, std::uint8_t goal, double sent);

  struct Subscriptions;
  mutable std::mutex mutex_;
  std::vector<std::string> names_;
  std::vector<std::size_t> counts_;
  std::vector<std::size_t> active_at_;  // per node, counts_ when it last reached active (0: never)
  std::ofstream csv_;
  std::deque<std::size_t> faults_;
  std::unique_ptr<Subscriptions> subscriptions_;  // last: destroyed first, no callback after
};

}  // namespace snake_dc::launch
