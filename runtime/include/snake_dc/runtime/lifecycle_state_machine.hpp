#pragma once
/// The ROS 2 managed-node state machine (rcl_lifecycle's default), with lifecycle_msgs ids.
/// Pure: no DDS, no threads. A LifecycleNode drives it and publishes what it reports.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace snake_dc::runtime {

/// lifecycle_msgs/State ids.
enum class State : std::uint8_t {
  kUnknown = 0,
  kUnconfigured = 1,
  kInactive = 2,
  kActive = 3,
  kFinalized = 4,
  kConfiguring = 10,
  kCleaningUp = 11,
  kShuttingDown = 12,
  kActivating = 13,
  kDeactivating = 14,
  kErrorProcessing = 15,
};

/// lifecycle_msgs/Transition ids: the public ones and the callback results.
enum class Transition : std::uint8_t {
  kCreate = 0,
  kConfigure = 1,
  kCleanup = 2,
  kActivate = 3,
  kDeactivate = 4,
  kUnconfiguredShutdown = 5,
  kInactiveShutdown = 6,
  kActiveShutdown = 7,
  kDestroy = 8,
  kOnConfigureSuccess = 10,
  kOnConfigureFailure = 11,
  kOnConfigureError = 12,
  kOnCleanupSuccess = 20,
  kOnCleanupFailure = 21,
  kOnCleanupError = 22,
  kOnActivateSuccess = 30,
  kOnActivateFailure = 31,
  kOnActivateError = 32,
  kOnDeactivateSuccess = 40,
  kOnDeactivateFailure = 41,
  kOnDeactivateError = 42,
  kOnShutdownSuccess = 50,
  kOnShutdownFailure = 51,
  kOnShutdownError = 52,
  kOnErrorSuccess = 60,
  kOnErrorFailure = 61,
  kOnErrorError = 62,
};

/// What a lifecycle callback returns (rclcpp_lifecycle's CallbackReturn).
enum class CallbackReturn { kSuccess, kFailure, kError };

/// "unconfigured", "configuring", ...
std::string label(State state);
/// "configure", "shutdown", "transition_success", ...
std::string label(Transition transition);
/// True for unconfigured, inactive, active, finalized.
bool is_primary(State state);

/// One edge of the machine.
struct TransitionDescription {
  Transition transition;
  State start;
  State goal;
};

/// Every state the machine can be in (10: primary and transition states).
std::vector<State> all_states();
/// The public transitions available from `state` (empty while in a transition state).
std::vector<TransitionDescription> available_transitions(State state);
/// Every edge of the machine, public and callback-result ones (for get_transition_graph).
std::vector<TransitionDescription> transition_graph();
/// A public transition from its start state to the primary state it ends in when it succeeds
/// ({configure, unconfigured, inactive}); nullopt for callback-result ids.
std::optional<TransitionDescription> when_it_succeeds(Transition transition);

/// Result of asking for a transition.
struct TransitionResult {
  bool accepted = false;  ///< false: not valid from the current state, nothing happened
  State final_state = State::kUnknown;
  CallbackReturn callback_return = CallbackReturn::kSuccess;  ///< of the main callback
  std::string error;                                          ///< why it was not accepted, or what the callback threw
};

/// The state machine with the node's callbacks.
class LifecycleStateMachine {
 public:
  struct Callbacks {
    std::function<CallbackReturn(State previous)> on_configure, on_cleanup, on_activate, on_deactivate, on_shutdown,
        on_error;
  };
  /// Called for each edge taken: the public one into the transition state, then the
  /// callback-result one into the goal.
  using EventSink = std::function<void(const TransitionDescription&)>;

  explicit LifecycleStateMachine(Callbacks callbacks, EventSink events = {});

  State state() const { return state_; }

  /// Runs `transition` from the current state: enter the transition state, call the callback,
  /// take the result edge (and on ERROR, error processing and on_error). Callbacks that throw
  /// count as ERROR. Invalid transitions are refused exactly as rclcpp_lifecycle refuses them.
  TransitionResult trigger(Transition transition);

  /// Resolves a ChangeState request: id when non-zero, else the label from the current state.
  std::optional<Transition> resolve(std::uint8_t id, const std::string& label) const;

 private:
  CallbackReturn call(const std::function<CallbackReturn(State)>& callback, State previous,
                      std::string* thrown = nullptr);
  void take(Transition transition, State goal);

  Callbacks callbacks_;
  EventSink events_;
  State state_ = State::kUnconfigured;
};

}  // namespace snake_dc::runtime
