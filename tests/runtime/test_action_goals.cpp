// The action protocol's rules apart from DDS: rcl_action's goal state machine (every status x
// every event), the cancel request's selection rules and the retention of finished goals.
#include <gtest/gtest.h>

#include <map>
#include <optional>

#include "snake_dc/runtime/action_goals.hpp"

using namespace snake_dc::runtime;

namespace {

GoalId id_of(std::uint8_t n) {
  GoalId id{};
  id[15] = n;
  return id;
}

}  // namespace

// rcl_action's _goal_state_transition_map, written out: anything not listed is refused.
TEST(ActionGoals, FullTransitionTable) {
  using S = GoalStatus;
  using E = GoalEvent;
  const std::map<std::pair<S, E>, S> allowed = {
      {{S::kAccepted, E::kExecute}, S::kExecuting},     {{S::kAccepted, E::kCancelGoal}, S::kCanceling},
      {{S::kExecuting, E::kCancelGoal}, S::kCanceling}, {{S::kExecuting, E::kSucceed}, S::kSucceeded},
      {{S::kExecuting, E::kAbort}, S::kAborted},        {{S::kCanceling, E::kSucceed}, S::kSucceeded},
      {{S::kCanceling, E::kAbort}, S::kAborted},        {{S::kCanceling, E::kCanceled}, S::kCanceled},
  };
  int checked = 0;
  for (const S s :
       {S::kUnknown, S::kAccepted, S::kExecuting, S::kCanceling, S::kSucceeded, S::kCanceled, S::kAborted}) {
    for (const E e : {E::kExecute, E::kCancelGoal, E::kSucceed, E::kAbort, E::kCanceled}) {
      const auto it = allowed.find({s, e});
      const std::optional<S> expected = it == allowed.end() ? std::nullopt : std::optional<S>(it->second);
      EXPECT_EQ(goal_transition(s, e), expected) << to_string(s) << " + " << to_string(e);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 35);
}

TEST(ActionGoals, AppliesEventsToKnownGoalsOnly) {
  ActionGoals goals;
  EXPECT_TRUE(goals.accept(id_of(1), 100));
  EXPECT_FALSE(goals.accept(id_of(1), 200)) << "a goal id is accepted once";
  EXPECT_EQ(goals.status(id_of(1)), GoalStatus::kAccepted);
  EXPECT_FALSE(goals.apply(id_of(1), GoalEvent::kSucceed, 150)) << "accepted cannot succeed before executing";
  EXPECT_TRUE(goals.apply(id_of(1), GoalEvent::kExecute, 150));
  EXPECT_TRUE(goals.apply(id_of(1), GoalEvent::kSucceed, 160));
  EXPECT_EQ(goals.status(id_of(1)), GoalStatus::kSucceeded);
  EXPECT_FALSE(goals.apply(id_of(2), GoalEvent::kExecute, 170));
  EXPECT_EQ(goals.status(id_of(2)), GoalStatus::kUnknown);
}

// rcl_action_process_cancel_request: id zero + stamp zero = all; id zero + stamp = at or before
// the stamp; id = that goal (+ those before the stamp); terminal goals are never selected.
TEST(ActionGoals, SelectsWhatACancelRequestNames) {
  ActionGoals goals;
  for (std::uint8_t n = 1; n <= 4; ++n) {
    goals.accept(id_of(n), 100 * n);  // accepted at 100, 200, 300, 400
    goals.apply(id_of(n), GoalEvent::kExecute, 100 * n);
  }
  goals.apply(id_of(2), GoalEvent::kAbort, 250);  // 2 has finished
  auto ids = [](const ActionGoals::CancelSelection& s) {
    std::vector<int> out;
    for (const auto& g : s.goals) out.push_back(g.id[15]);
    return out;
  };
  auto all = goals.select_for_cancel(GoalId{}, 0);
  EXPECT_EQ(ids(all), (std::vector<int>{1, 3, 4}));
  EXPECT_EQ(all.error, CancelError::kNone);
  EXPECT_EQ(ids(goals.select_for_cancel(GoalId{}, 300)), (std::vector<int>{1, 3})) << "at or before the stamp";
  EXPECT_EQ(ids(goals.select_for_cancel(GoalId{}, 50)), (std::vector<int>{}));
  EXPECT_EQ(goals.select_for_cancel(GoalId{}, 50).error, CancelError::kNone);
  EXPECT_EQ(ids(goals.select_for_cancel(id_of(4), 0)), (std::vector<int>{4}));
  EXPECT_EQ(ids(goals.select_for_cancel(id_of(4), 100)), (std::vector<int>{4, 1})) << "the goal, then the older ones";
  const auto unknown = goals.select_for_cancel(id_of(9), 0);
  EXPECT_TRUE(unknown.goals.empty());
  EXPECT_EQ(unknown.error, CancelError::kUnknownGoalId);
  const auto terminated = goals.select_for_cancel(id_of(2), 0);
  EXPECT_TRUE(terminated.goals.empty());
  EXPECT_EQ(terminated.error, CancelError::kGoalTerminated);
  EXPECT_EQ(ids(goals.select_for_cancel(id_of(2), 100)), (std::vector<int>{1}))
      << "a terminated id with a stamp still cancels the older goals, without an error";
  EXPECT_EQ(goals.select_for_cancel(id_of(2), 100).error, CancelError::kNone);
}

TEST(ActionGoals, KeepsFinishedGoalsForTheResultTimeout) {
  ActionGoals goals(1000);
  goals.accept(id_of(1), 0);
  goals.accept(id_of(2), 0);
  goals.apply(id_of(1), GoalEvent::kExecute, 0);
  goals.apply(id_of(1), GoalEvent::kAbort, 500);
  EXPECT_TRUE(goals.expire(1500).empty()) << "finished 1000 ns ago: kept";
  const auto gone = goals.expire(1501);
  ASSERT_EQ(gone.size(), 1u);
  EXPECT_EQ(gone[0], id_of(1));
  EXPECT_EQ(goals.status(id_of(1)), GoalStatus::kUnknown);
  EXPECT_EQ(goals.status(id_of(2)), GoalStatus::kAccepted) << "running goals never expire";
  EXPECT_EQ(goals.goals().size(), 1u);
}

TEST(ActionGoals, PrintsIdsAsRos2Does) {
  GoalId id{};
  for (std::size_t i = 0; i < id.size(); ++i) id[i] = static_cast<std::uint8_t>(i * 17);
  EXPECT_EQ(to_string(id), "00112233445566778899aabbccddeeff");
  EXPECT_STREQ(to_string(GoalStatus::kCanceling), "canceling");
}
