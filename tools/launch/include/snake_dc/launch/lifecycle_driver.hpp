#pragma once
/// Drives the launch's nodes through their lifecycles: in-process nodes directly, process nodes
/// through their ~/change_state services (one client per node for the whole run: clients created
/// at shutdown time, under full traffic, raced discovery and lost a request, seen in CI).

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "snake_dc/launch/node_supervisor.hpp"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/lifecycle_state_machine.hpp"

namespace snake_dc::launch {

class LifecycleDriver {
 public:
  /// Clients for every process node of `nodes` on `participant` (both must outlive the driver).
  LifecycleDriver(runtime::DdsParticipant& participant, const std::string& ns, std::vector<RunningNode>& nodes);
  ~LifecycleDriver();
  /// Requests transition `t` of node `index`; true if it was accepted and succeeded. Waits up to
  /// 10 s for the service and 120 s for configure (it may load a world), 5 s for deactivate, and
  /// no longer once the node's process has ended or a stop is asked (checked every 50 ms): then
  /// problem() says which ("died during configure: killed by signal 11 (SIGSEGV)"). Unanswered
  /// for 2 s, it asks the node's state: a lost reply (the node at the goal) is a success, a lost
  /// request (the node still at the start, or no answer) is sent again until the deadline, the
  /// wait between sends doubling from the third on (2, 2, 4, 8, 16, 16 ... s).
  bool transition(std::size_t index, runtime::Transition t);
  /// From now on, a transition in progress gives up as soon as `*stop` is true (Ctrl-C).
  void give_up_when(const std::atomic<bool>* stop) { stop_ = stop; }
  /// Why the last failed transition failed, beyond a refusal ("" when the node answered).
  const std::string& problem() const { return problem_; }
  /// Configures in order, runs `between`, then activates in reverse (controller, HAL, sim: physics
  /// starts when everybody listens). False at the first failure: `failed` is that node's index,
  /// `what` says "failed to configure", "failed to activate", or problem() with the node's log.
  bool bring_up(std::size_t& failed, std::string& what, const std::function<void()>& between = {});
  /// Deactivates every node in order (simulator first: physics stops), ignoring failures.
  void deactivate_all();

 private:
  /// The node's state from its ~/get_state (a short wait), nullopt without an answer.
  std::optional<runtime::State> state_of(std::size_t index);

  struct Clients;
  std::vector<RunningNode>& nodes_;
  std::unique_ptr<Clients> clients_;
  const std::atomic<bool>* stop_ = nullptr;
  std::string problem_;
  /// A warning on its own line (ending bring_up's open "configure <node>" line first).
  void warn(const std::string& text);
  bool line_open_ = false;  // bring_up printed "configure <node>" and not yet its end
};

}  // namespace snake_dc::launch
