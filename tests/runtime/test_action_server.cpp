// The action server and client over DDS in one process: send_goal, feedback, get_result that
// waits for the end, cancel with every return code, the status topic, duplicate ids and the
// result timeout; in both rmw service wire formats.
#include <gtest/gtest.h>

#include <atomic>

#include "../helpers/test_support.hpp"
#include "snake_dc/interfaces/traverse_action.hpp"
#include "snake_dc/runtime/action_client.hpp"
#include "snake_dc/runtime/action_server.hpp"

using namespace snake_dc::runtime;
using namespace snake_dc::test;
using snake_dc::interfaces::TraverseAction;
using std::chrono::milliseconds;

namespace {

constexpr milliseconds kWait{5000};

// A server whose owner accepts goals with tolerance > 0 and takes cancel requests when asked to.
struct Owner {
  explicit Owner(DdsParticipant& p, const std::string& name, std::int64_t result_timeout_ns = 900'000'000'000) {
    ActionServer<TraverseAction>::Callbacks cb;
    cb.goal = [this](const GoalId&, const TraverseAction::Goal& g) {
      return g.tolerance() > 0 ? std::string() : std::string("tolerance must be > 0");
    };
    cb.accepted = [this](const GoalId& id, const TraverseAction::Goal&) {
      accepted_ids.push_back(id);
      server->execute(id);
    };
    cb.cancel = [this](const GoalId&) { return take_cancel.load(); };
    server = std::make_unique<ActionServer<TraverseAction>>(
        p, name, cb, [this] { return clock.load(); }, result_timeout_ns);
  }
  std::atomic<std::int64_t> clock{1'000'000'000};
  std::atomic<bool> take_cancel{true};
  std::vector<GoalId> accepted_ids;  // listener thread; read after the goal's reply
  std::unique_ptr<ActionServer<TraverseAction>> server;
};

TraverseAction::Goal goal(double tolerance = 0.1) {
  TraverseAction::Goal g;
  g.target().x(1.0);
  g.tolerance(tolerance);
  return g;
}

TraverseAction::Result result(std::uint8_t outcome, const std::string& message) {
  TraverseAction::Result r;
  r.outcome(outcome);
  r.message(message);
  return r;
}

class ActionServerTest : public ::testing::TestWithParam<ServiceFormat> {
 protected:
  DdsParticipant participant_{"action_test"};
  const std::string name_ = unique("/action_test") + (GetParam() == ServiceFormat::kFastrtps ? "_f" : "_c");
};

}  // namespace

TEST_P(ActionServerTest, RunsAGoalFromSendGoalToResultWithFeedback) {
  Owner owner(participant_, name_);
  std::vector<double> heard;
  std::mutex heard_mutex;
  ActionClient<TraverseAction> client(participant_, name_, GetParam(),
                                      [&](const GoalId&, const TraverseAction::Feedback& f) {
                                        std::lock_guard<std::mutex> lock(heard_mutex);
                                        heard.push_back(f.distance_remaining());
                                      });
  ASSERT_TRUE(client.wait_for_server(kWait));
  const auto sent = client.send_goal(goal(), kWait);
  ASSERT_TRUE(sent);
  EXPECT_TRUE(sent->accepted);
  EXPECT_EQ(sent->stamp_ns, 1'000'000'000) << "the stamp is the server's clock";
  ASSERT_TRUE(client.wait_for_status(sent->id, GoalStatus::kExecuting, kWait));
  EXPECT_EQ(owner.server->status(sent->id), GoalStatus::kExecuting);

  // get_result before the end is answered at the end.
  std::optional<ActionClient<TraverseAction>::ResultResponse> got;
  std::thread waiter([&] { got = client.get_result(sent->id, milliseconds(10000)); });
  for (double d : {0.75, 0.5, 0.25}) {
    TraverseAction::Feedback f;
    f.distance_remaining(d);
    EXPECT_TRUE(owner.server->publish_feedback(sent->id, f));
  }
  ASSERT_TRUE(wait_until([&] {
    std::lock_guard<std::mutex> lock(heard_mutex);
    return heard.size() == 3;
  }));
  EXPECT_EQ(heard, (std::vector<double>{0.75, 0.5, 0.25}));
  std::this_thread::sleep_for(milliseconds(200));  // the get_result request is with the server now
  EXPECT_FALSE(got.has_value()) << "answered before the goal ended";
  owner.clock = 3'000'000'000;
  EXPECT_TRUE(owner.server->finish(sent->id, GoalStatus::kSucceeded, result(1, "reached")));
  waiter.join();
  ASSERT_TRUE(got);
  EXPECT_EQ(got->status, GoalStatus::kSucceeded);
  EXPECT_EQ(got->result.message(), "reached");
  EXPECT_TRUE(client.wait_for_status(sent->id, GoalStatus::kSucceeded, kWait));
  // A finished goal: feedback refused, a second finish refused, the result still there.
  EXPECT_FALSE(owner.server->publish_feedback(sent->id, TraverseAction::Feedback{}));
  EXPECT_FALSE(owner.server->finish(sent->id, GoalStatus::kAborted, result(2, "again")));
  const auto again = client.get_result(sent->id, kWait);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->result.message(), "reached");
}

TEST_P(ActionServerTest, RejectsWhatTheOwnerRefusesAndKnowsNothingOfIt) {
  Owner owner(participant_, name_);
  ActionClient<TraverseAction> client(participant_, name_, GetParam());
  ASSERT_TRUE(client.wait_for_server(kWait));
  const auto sent = client.send_goal(goal(0.0), kWait);
  ASSERT_TRUE(sent);
  EXPECT_FALSE(sent->accepted);
  EXPECT_EQ(owner.server->status(sent->id), GoalStatus::kUnknown);
  const auto r = client.get_result(sent->id, kWait);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, GoalStatus::kUnknown) << "rclcpp answers an unknown goal at once with STATUS_UNKNOWN";
}

TEST_P(ActionServerTest, RefusesAGoalIdItAlreadyKnows) {
  Owner owner(participant_, name_);
  ServiceClient<TraverseAction::SendGoalRequestPST, TraverseAction::SendGoalResponsePST> raw(
      participant_, name_ + "/_action/send_goal", GetParam());
  ASSERT_TRUE(raw.wait_for_service(kWait));
  TraverseAction::SendGoalRequestPST::type request;
  request.goal_id().uuid(GoalId{7, 7, 7});
  request.goal(goal());
  const auto first = raw.call(request, kWait);
  const auto second = raw.call(request, kWait);
  ASSERT_TRUE(first && second);
  EXPECT_TRUE(first->accepted());
  EXPECT_FALSE(second->accepted());
  EXPECT_EQ(owner.accepted_ids.size(), 1u);
}

TEST_P(ActionServerTest, CancelsByTheRulesAndAnswersEveryReturnCode) {
  Owner owner(participant_, name_);
  ActionClient<TraverseAction> client(participant_, name_, GetParam());
  ASSERT_TRUE(client.wait_for_server(kWait));
  const auto a = client.send_goal(goal(), kWait);
  owner.clock = 2'000'000'000;
  const auto b = client.send_goal(goal(), kWait);
  ASSERT_TRUE(a && b && a->accepted && b->accepted);
  namespace C = action_msgs::srv::CancelGoal_Response_Constants;

  // Refused by the owner: ERROR_REJECTED, nothing canceling.
  owner.take_cancel = false;
  auto c = client.cancel(a->id, kWait);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->return_code(), C::ERROR_REJECTED);
  EXPECT_TRUE(c->goals_canceling().empty());
  EXPECT_EQ(owner.server->status(a->id), GoalStatus::kExecuting);
  owner.take_cancel = true;

  // Unknown id.
  c = client.cancel(GoalId{9}, kWait);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->return_code(), C::ERROR_UNKNOWN_GOAL_ID);

  // By stamp: only a (accepted at 1 s) is at or before 1.5 s.
  c = client.cancel(GoalId{}, kWait, 1'500'000'000);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->return_code(), C::ERROR_NONE);
  ASSERT_EQ(c->goals_canceling().size(), 1u);
  EXPECT_EQ(c->goals_canceling()[0].goal_id().uuid(), a->id);
  EXPECT_EQ(action_stamp_ns(c->goals_canceling()[0].stamp()), 1'000'000'000);
  ASSERT_TRUE(client.wait_for_status(a->id, GoalStatus::kCanceling, kWait));
  EXPECT_EQ(owner.server->status(b->id), GoalStatus::kExecuting);
  EXPECT_TRUE(owner.server->finish(a->id, GoalStatus::kCanceled, result(3, "canceled")));
  const auto ra = client.get_result(a->id, kWait);
  ASSERT_TRUE(ra);
  EXPECT_EQ(ra->status, GoalStatus::kCanceled);

  // A finished goal: ERROR_GOAL_TERMINATED.
  c = client.cancel(a->id, kWait);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->return_code(), C::ERROR_GOAL_TERMINATED);

  // Everything: b.
  c = client.cancel(GoalId{}, kWait);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->return_code(), C::ERROR_NONE);
  ASSERT_EQ(c->goals_canceling().size(), 1u);
  EXPECT_EQ(c->goals_canceling()[0].goal_id().uuid(), b->id);
  EXPECT_EQ(owner.server->status(b->id), GoalStatus::kCanceling);
}

TEST_P(ActionServerTest, ForgetsFinishedGoalsAfterTheResultTimeout) {
  Owner owner(participant_, name_, 1'000'000'000);
  ActionClient<TraverseAction> client(participant_, name_, GetParam());
  ASSERT_TRUE(client.wait_for_server(kWait));
  const auto a = client.send_goal(goal(), kWait);
  ASSERT_TRUE(a && a->accepted);
  EXPECT_TRUE(owner.server->finish(a->id, GoalStatus::kAborted, result(2, "jammed")));
  owner.clock = 2'000'000'001;                     // finished at 1 s, kept 1 s
  const auto b = client.send_goal(goal(), kWait);  // the server expires goals as it takes new ones
  ASSERT_TRUE(b && b->accepted);
  const auto r = client.get_result(a->id, kWait);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, GoalStatus::kUnknown);
}

INSTANTIATE_TEST_SUITE_P(BothWireFormats, ActionServerTest,
                         ::testing::Values(ServiceFormat::kFastrtps, ServiceFormat::kCyclonedds),
                         [](const ::testing::TestParamInfo<ServiceFormat>& p) {
                           return p.param == ServiceFormat::kFastrtps ? "rmw_fastrtps" : "rmw_cyclonedds";
                         });
