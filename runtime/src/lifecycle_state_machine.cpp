#include "snake_dc/runtime/lifecycle_state_machine.hpp"

#include <exception>

namespace snake_dc::runtime {

std::string label(State state) {
  switch (state) {
    case State::kUnknown:
      return "unknown";
    case State::kUnconfigured:
      return "unconfigured";
    case State::kInactive:
      return "inactive";
    case State::kActive:
      return "active";
    case State::kFinalized:
      return "finalized";
    case State::kConfiguring:
      return "configuring";
    case State::kCleaningUp:
      return "cleaningup";
    case State::kShuttingDown:
      return "shuttingdown";
    case State::kActivating:
      return "activating";
    case State::kDeactivating:
      return "deactivating";
    case State::kErrorProcessing:
      return "errorprocessing";
  }
  return "unknown";
}

std::string label(Transition transition) {
  switch (transition) {
    case Transition::kCreate:
      return "create";
    case Transition::kConfigure:
      return "configure";
    case Transition::kCleanup:
      return "cleanup";
    case Transition::kActivate:
      return "activate";
    case Transition::kDeactivate:
      return "deactivate";
    case Transition::kUnconfiguredShutdown:
    case Transition::kInactiveShutdown:
    case Transition::kActiveShutdown:
      return "shutdown";
    case Transition::kDestroy:
      return "destroy";
    default:
      break;
  }
  switch (static_cast<int>(transition) % 10) {
    case 0:
      return "transition_success";
    case 1:
      return "transition_failure";
    default:
      return "transition_error";
  }
}

bool is_primary(State s) {
  return s == State::kUnconfigured || s == State::kInactive || s == State::kActive || s == State::kFinalized;
}

std::vector<State> all_states() {
  return {State::kUnconfigured, State::kInactive,       State::kActive,       State::kFinalized,
          State::kConfiguring,  State::kCleaningUp,     State::kShuttingDown, State::kActivating,
          State::kDeactivating, State::kErrorProcessing};
}

namespace {

struct Step {
  State transition_state;
  State on_success, on_failure;
  Transition success, failure, error;
};

// The main callback edges of rcl_lifecycle's default state machine.
std::optional<Step> step_of(Transition t) {
  using S = State;
  using T = Transition;
  switch (t) {
    case T::kConfigure:
      return Step{S::kConfiguring,        S::kInactive,           S::kUnconfigured,
                  T::kOnConfigureSuccess, T::kOnConfigureFailure, T::kOnConfigureError};
    case T::kCleanup:
      return Step{S::kCleaningUp,       S::kUnconfigured,     S::kInactive,
                  T::kOnCleanupSuccess, T::kOnCleanupFailure, T::kOnCleanupError};
    case T::kActivate:
      return Step{S::kActivating,        S::kActive,         S::kInactive, T::kOnActivateSuccess,
                  T::kOnActivateFailure, T::kOnActivateError};
    case T::kDeactivate:
      return Step{S::kDeactivating,        S::kInactive,         S::kActive, T::kOnDeactivateSuccess,
                  T::kOnDeactivateFailure, T::kOnDeactivateError};
    case T::kUnconfiguredShutdown:
    case T::kInactiveShutdown:
    case T::kActiveShutdown:
      // rcl: shutting down ends in finalized whether on_shutdown succeeds or fails.
      return Step{S::kShuttingDown,      S::kFinalized,         S::kFinalized,
                  T::kOnShutdownSuccess, T::kOnShutdownFailure, T::kOnShutdownError};
    default:
      return std::nullopt;
  }
}

}  // namespace

std::vector<TransitionDescription> available_transitions(State state) {
  using S = State;
  using T = Transition;
  switch (state) {
    case S::kUnconfigured:
      return {{T::kConfigure, S::kUnconfigured, S::kConfiguring},
              {T::kUnconfiguredShutdown, S::kUnconfigured, S::kShuttingDown}};
    case S::kInactive:
      return {{T::kCleanup, S::kInactive, S::kCleaningUp},
              {T::kActivate, S::kInactive, S::kActivating},
              {T::kInactiveShutdown, S::kInactive, S::kShuttingDown}};
    case S::kActive:
      return {{T::kDeactivate, S::kActive, S::kDeactivating}, {T::kActiveShutdown, S::kActive, S::kShuttingDown}};
    default:
      return {};
  }
}

std::vector<TransitionDescription> transition_graph() {
  std::vector<TransitionDescription> graph;
  for (State s : {State::kUnconfigured, State::kInactive, State::kActive}) {
    for (const auto& d : available_transitions(s)) {
      graph.push_back(d);
      const auto step = step_of(d.transition);
      graph.push_back({step->success, step->transition_state, step->on_success});
      graph.push_back({step->failure, step->transition_state, step->on_failure});
      graph.push_back({step->error, step->transition_state, State::kErrorProcessing});
    }
  }
  graph.push_back({Transition::kOnErrorSuccess, State::kErrorProcessing, State::kUnconfigured});
  graph.push_back({Transition::kOnErrorFailure, State::kErrorProcessing, State::kFinalized});
  graph.push_back({Transition::kOnErrorError, State::kErrorProcessing, State::kFinalized});
  return graph;
}

std::optional<TransitionDescription> when_it_succeeds(Transition transition) {
  for (State s : {State::kUnconfigured, State::kInactive, State::kActive})
    for (const auto& d : available_transitions(s))
      if (d.transition == transition) return TransitionDescription{transition, s, step_of(transition)->on_success};
  return std::nullopt;
}

LifecycleStateMachine::LifecycleStateMachine(Callbacks callbacks, EventSink events)
    : callbacks_(std::move(callbacks)), events_(std::move(events)) {}

std::optional<Transition> LifecycleStateMachine::resolve(std::uint8_t id, const std::string& text) const {
  for (const auto& d : available_transitions(state_)) {
    if (id != 0 && static_cast<std::uint8_t>(d.transition) == id) return d.transition;
    if (id == 0 && !text.empty() && label(d.transition) == text) return d.transition;
  }
  return std::nullopt;
}

CallbackReturn LifecycleStateMachine::call(const std::function<CallbackReturn(State)>& callback, State previous,
                                           std::string* thrown) {
  if (!callback) return CallbackReturn::kSuccess;  // rclcpp's default callbacks succeed
  try {
    return callback(previous);
  } catch (const std::exception& e) {
    if (thrown) *thrown = e.what();
    return CallbackReturn::kError;
  }
}

void LifecycleStateMachine::take(Transition transition, State goal) {
  const TransitionDescription edge{transition, state_, goal};
  state_ = goal;
  if (events_) events_(edge);
}

TransitionResult LifecycleStateMachine::trigger(Transition transition) {
  TransitionResult result;
  bool valid = false;
  for (const auto& d : available_transitions(state_)) valid |= d.transition == transition;
  if (!valid) {
    result.final_state = state_;
    result.error = "Unable to start transition " + std::to_string(static_cast<int>(transition)) + " (" +
                   label(transition) + ") from current state " + label(state_) + ": Transition is not registered.";
    return result;
  }
  const auto step = *step_of(transition);
  const State previous = state_;
  take(transition, step.transition_state);
  const std::function<CallbackReturn(State)>* callback = nullptr;
  switch (transition) {
    case Transition::kConfigure:
      callback = &callbacks_.on_configure;
      break;
    case Transition::kCleanup:
      callback = &callbacks_.on_cleanup;
      break;
    case Transition::kActivate:
      callback = &callbacks_.on_activate;
      break;
    case Transition::kDeactivate:
      callback = &callbacks_.on_deactivate;
      break;
    default:
      callback = &callbacks_.on_shutdown;
      break;
  }
  result.accepted = true;
  std::string thrown;
  result.callback_return = call(*callback, previous, &thrown);
  if (!thrown.empty()) result.error = "transition " + label(transition) + " threw: " + thrown;
  switch (result.callback_return) {
    case CallbackReturn::kSuccess:
      take(step.success, step.on_success);
      break;
    case CallbackReturn::kFailure:
      take(step.failure, step.on_failure);
      break;
    case CallbackReturn::kError: {
      take(step.error, State::kErrorProcessing);
      switch (call(callbacks_.on_error, previous)) {
        case CallbackReturn::kSuccess:
          take(Transition::kOnErrorSuccess, State::kUnconfigured);
          break;
        case CallbackReturn::kFailure:
          take(Transition::kOnErrorFailure, State::kFinalized);
          break;
        case CallbackReturn::kError:
          take(Transition::kOnErrorError, State::kFinalized);
          break;
      }
      break;
    }
  }
  result.final_state = state_;
  return result;
}

}  // namespace snake_dc::runtime
