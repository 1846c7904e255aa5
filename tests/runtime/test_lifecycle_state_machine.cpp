#include <gtest/gtest.h>

#include <map>
#include <stdexcept>
#include <tuple>
#include <vector>

#include "snake_dc/runtime/lifecycle_state_machine.hpp"

using namespace snake_dc::runtime;

namespace {

// Drives a machine to `target` with every callback succeeding.
LifecycleStateMachine machine_in(State target, std::vector<TransitionDescription>* events,
                                 CallbackReturn* next_return) {
  LifecycleStateMachine::Callbacks cb;
  auto ret = [next_return](State) { return *next_return; };
  cb.on_configure = cb.on_cleanup = cb.on_activate = cb.on_deactivate = cb.on_shutdown = ret;
  cb.on_error = [](State) { return CallbackReturn::kSuccess; };
  LifecycleStateMachine m(cb, [events](const TransitionDescription& d) { events->push_back(d); });
  const CallbackReturn saved = *next_return;
  *next_return = CallbackReturn::kSuccess;
  if (target == State::kInactive || target == State::kActive) m.trigger(Transition::kConfigure);
  if (target == State::kActive) m.trigger(Transition::kActivate);
  if (target == State::kFinalized) m.trigger(Transition::kUnconfiguredShutdown);
  *next_return = saved;
  events->clear();
  return m;
}

struct Expected {
  bool accepted;
  State end;
};

}  // namespace

// Every primary state x every public transition x every callback result.
TEST(LifecycleStateMachine, FullTransitionTable) {
  using S = State;
  using T = Transition;
  using R = CallbackReturn;
  const std::vector<T> transitions = {
      T::kConfigure,        T::kCleanup,       T::kActivate, T::kDeactivate, T::kUnconfiguredShutdown,
      T::kInactiveShutdown, T::kActiveShutdown};
  // (start, transition) -> end state for SUCCESS, FAILURE; ERROR always goes through error
  // processing to unconfigured (on_error succeeds here). Missing entries are refused.
  const std::map<std::pair<S, T>, std::pair<S, S>> table = {
      {{S::kUnconfigured, T::kConfigure}, {S::kInactive, S::kUnconfigured}},
      {{S::kUnconfigured, T::kUnconfiguredShutdown}, {S::kFinalized, S::kFinalized}},
      {{S::kInactive, T::kCleanup}, {S::kUnconfigured, S::kInactive}},
      {{S::kInactive, T::kActivate}, {S::kActive, S::kInactive}},
      {{S::kInactive, T::kInactiveShutdown}, {S::kFinalized, S::kFinalized}},
      {{S::kActive, T::kDeactivate}, {S::kInactive, S::kActive}},
      {{S::kActive, T::kActiveShutdown}, {S::kFinalized, S::kFinalized}},
  };
  const std::map<T, S> transition_state = {{T::kConfigure, S::kConfiguring},
                                           {T::kCleanup, S::kCleaningUp},
                                           {T::kActivate, S::kActivating},
                                           {T::kDeactivate, S::kDeactivating},
                                           {T::kUnconfiguredShutdown, S::kShuttingDown},
                                           {T::kInactiveShutdown, S::kShuttingDown},
                                           {T::kActiveShutdown, S::kShuttingDown}};
  int checked = 0;
  for (S start : {S::kUnconfigured, S::kInactive, S::kActive, S::kFinalized}) {
    for (T t : transitions) {
      for (R r : {R::kSuccess, R::kFailure, R::kError}) {
        std::vector<TransitionDescription> events;
        R next = r;
        auto m = machine_in(start, &events, &next);
        ASSERT_EQ(m.state(), start);
        const auto result = m.trigger(t);
        const auto it = table.find({start, t});
        ++checked;
        if (it == table.end()) {
          EXPECT_FALSE(result.accepted) << label(start) << " " << int(t);
          EXPECT_EQ(m.state(), start);
          EXPECT_TRUE(events.empty());
          EXPECT_NE(result.error.find("Transition is not registered"), std::string::npos);
          continue;
        }
        ASSERT_TRUE(result.accepted);
        EXPECT_EQ(result.callback_return, r);
        const S expected = r == R::kSuccess   ? it->second.first
                           : r == R::kFailure ? it->second.second
                                              : S::kUnconfigured;
        EXPECT_EQ(m.state(), expected) << label(start) << " " << int(t) << " " << int(r);
        EXPECT_EQ(result.final_state, expected);
        // Events: public edge into the transition state, then the result edge.
        ASSERT_GE(events.size(), 2u);
        EXPECT_EQ(events[0].transition, t);
        EXPECT_EQ(events[0].start, start);
        EXPECT_EQ(events[0].goal, transition_state.at(t));
        const int base = static_cast<int>(t) >= 5 ? 50 : static_cast<int>(t) * 10;
        EXPECT_EQ(static_cast<int>(events[1].transition), base + static_cast<int>(r));
        if (r == R::kError) {
          EXPECT_EQ(events[1].goal, S::kErrorProcessing);
          ASSERT_EQ(events.size(), 3u);
          EXPECT_EQ(events[2].transition, T::kOnErrorSuccess);
          EXPECT_EQ(events[2].goal, S::kUnconfigured);
        } else {
          EXPECT_EQ(events.size(), 2u);
        }
      }
    }
  }
  EXPECT_EQ(checked, 4 * 7 * 3);
}

TEST(LifecycleStateMachine, OnErrorFailureOrErrorFinalizes) {
  for (CallbackReturn on_error : {CallbackReturn::kFailure, CallbackReturn::kError}) {
    LifecycleStateMachine::Callbacks cb;
    cb.on_configure = [](State) { return CallbackReturn::kError; };
    cb.on_error = [on_error](State) { return on_error; };
    LifecycleStateMachine m(cb);
    m.trigger(Transition::kConfigure);
    EXPECT_EQ(m.state(), State::kFinalized);
  }
}

TEST(LifecycleStateMachine, ThrowingCallbackCountsAsError) {
  LifecycleStateMachine::Callbacks cb;
  cb.on_configure = [](State) -> CallbackReturn { throw std::runtime_error("boom"); };
  State seen_previous = State::kUnknown;
  cb.on_error = [&](State previous) {
    seen_previous = previous;
    return CallbackReturn::kSuccess;
  };
  LifecycleStateMachine m(cb);
  const auto r = m.trigger(Transition::kConfigure);
  EXPECT_EQ(r.callback_return, CallbackReturn::kError);
  EXPECT_EQ(m.state(), State::kUnconfigured);
  EXPECT_EQ(seen_previous, State::kUnconfigured);
}

TEST(LifecycleStateMachine, AvailableTransitionsAndLabels) {
  const auto from_unconfigured = available_transitions(State::kUnconfigured);
  ASSERT_EQ(from_unconfigured.size(), 2u);
  EXPECT_EQ(from_unconfigured[0].transition, Transition::kConfigure);
  EXPECT_EQ(from_unconfigured[1].transition, Transition::kUnconfiguredShutdown);
  EXPECT_EQ(available_transitions(State::kInactive).size(), 3u);
  EXPECT_EQ(available_transitions(State::kActive).size(), 2u);
  EXPECT_TRUE(available_transitions(State::kFinalized).empty());
  EXPECT_TRUE(available_transitions(State::kConfiguring).empty());
  EXPECT_EQ(all_states().size(), 10u);
  EXPECT_EQ(label(State::kErrorProcessing), "errorprocessing");
  EXPECT_EQ(label(Transition::kActiveShutdown), "shutdown");
  EXPECT_EQ(label(Transition::kOnActivateFailure), "transition_failure");
  EXPECT_EQ(transition_graph().size(), 7u * 4u + 3u);
}

TEST(LifecycleStateMachine, ResolveByIdOrLabelFromCurrentState) {
  LifecycleStateMachine m({});
  EXPECT_EQ(m.resolve(1, ""), Transition::kConfigure);
  EXPECT_EQ(m.resolve(0, "configure"), Transition::kConfigure);
  EXPECT_EQ(m.resolve(0, "shutdown"), Transition::kUnconfiguredShutdown);
  EXPECT_FALSE(m.resolve(3, "").has_value());  // activate is not available yet
  EXPECT_FALSE(m.resolve(0, "activate").has_value());
  m.trigger(Transition::kConfigure);
  EXPECT_EQ(m.resolve(0, "shutdown"), Transition::kInactiveShutdown);
}

TEST(LifecycleStateMachine, WhenItSucceedsGivesEveryPublicTransitionsStartAndGoal) {
  using E = std::tuple<Transition, State, State>;
  const std::vector<E> table = {{Transition::kConfigure, State::kUnconfigured, State::kInactive},
                                {Transition::kCleanup, State::kInactive, State::kUnconfigured},
                                {Transition::kActivate, State::kInactive, State::kActive},
                                {Transition::kDeactivate, State::kActive, State::kInactive},
                                {Transition::kUnconfiguredShutdown, State::kUnconfigured, State::kFinalized},
                                {Transition::kInactiveShutdown, State::kInactive, State::kFinalized},
                                {Transition::kActiveShutdown, State::kActive, State::kFinalized}};
  for (const auto& [t, start, goal] : table) {
    const auto edge = when_it_succeeds(t);
    ASSERT_TRUE(edge) << label(t);
    EXPECT_EQ(edge->start, start) << label(t);
    EXPECT_EQ(edge->goal, goal) << label(t);
  }
  EXPECT_FALSE(when_it_succeeds(Transition::kOnConfigureSuccess));
  EXPECT_FALSE(when_it_succeeds(Transition::kCreate));
}
