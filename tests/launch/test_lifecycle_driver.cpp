// The lifecycle driver against a node whose first request or whose reply is lost, as discovery
// racing under load loses them: a lost request is sent again, a lost reply is read from the state;
// and against a node that answers get_state at once but serves transitions only after a while.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <mutex>
#include <thread>

#include "../helpers/test_support.hpp"
#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "lifecycle_msgs/srv/GetStatePubSubTypes.h"
#include "snake_dc/launch/lifecycle_driver.hpp"
#include "snake_dc/runtime/service.hpp"

using namespace snake_dc;
using runtime::State;
using runtime::Transition;
namespace ls = lifecycle_msgs::srv;

namespace {

/// A node's change_state and get_state that lose what they are told to: the first request
/// (dropped unseen), the first kLostRequests, or every reply (the transition is made, nothing is
/// answered); or, kLateStart, that queue every request and serve them only kLateServe after start
/// (a node slow to serve whose get_state already answers "unconfigured").
class LossyNode {
 public:
  enum class Loses { kFirstRequest, kFirstRequests, kReplies, kLateStart, kFirstRequestAndQuietState };
  /// kFirstRequests: how many.
  static constexpr int kLostRequests = 3;
  /// kLateStart: between the third send (at 4 s) and the fourth (at 8 s).
  static constexpr auto kLateServe = std::chrono::seconds(6);
  /// kFirstRequestAndQuietState: get_state answers nothing this long (a new process whose
  /// services are not matched yet, beside a crashed one's stale endpoints that answer nothing).
  static constexpr auto kQuietState = std::chrono::seconds(10);

  LossyNode(runtime::DdsParticipant& participant, const std::string& fqn, Loses loses)
      : loses_(loses),
        change_state_(
            participant, fqn + "/change_state",
            [this](const ls::ChangeState_Request& request, const runtime::RequestId& id) {
              ++requests_;
              if (requests_ == 1 && (loses_ == Loses::kFirstRequest || loses_ == Loses::kFirstRequestAndQuietState))
                return;
              if (requests_ <= kLostRequests && loses_ == Loses::kFirstRequests) return;
              if (loses_ == Loses::kLateStart) {
                std::lock_guard<std::mutex> lock(mutex_);
                queued_.push_back({request, id});
                return;
              }
              serve(request, id);
            }),
        get_state_(participant, fqn + "/get_state", [this](const ls::GetState_Request&, const runtime::RequestId& id) {
          if (loses_ == Loses::kFirstRequestAndQuietState && std::chrono::steady_clock::now() < made_ + kQuietState)
            return;
          ls::GetState_Response reply;
          reply.current_state().id(static_cast<std::uint8_t>(state_.load()));
          get_state_.reply(id, reply);
        }) {}

  ~LossyNode() {
    if (late_.joinable()) late_.join();
  }

  /// kLateStart: serves what came so far once kLateServe has passed since `start`.
  void start_late(std::chrono::steady_clock::time_point start) {
    late_ = std::thread([this, start] {
      std::this_thread::sleep_until(start + kLateServe);  // the slowness under test
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& [request, id] : queued_) serve(request, id);
      queued_.clear();
    });
  }
  int requests() const { return requests_; }
  State state() const { return state_; }

 private:
  void serve(const ls::ChangeState_Request& request, const runtime::RequestId& id) {
    const auto edge = runtime::when_it_succeeds(Transition(request.transition().id()));
    const bool ok = edge && edge->start == state_;
    if (ok) state_ = edge->goal;
    if (loses_ == Loses::kReplies) return;
    ls::ChangeState_Response reply;
    reply.success(ok);
    change_state_.reply(id, reply);
  }
  Loses loses_;
  const std::chrono::steady_clock::time_point made_ = std::chrono::steady_clock::now();
  std::mutex mutex_;
  std::deque<std::pair<ls::ChangeState_Request, runtime::RequestId>> queued_;
  std::thread late_;
  std::atomic<int> requests_{0};
  std::atomic<State> state_{State::kUnconfigured};
  runtime::ServiceServer<ls::ChangeState_RequestPubSubType, ls::ChangeState_ResponsePubSubType> change_state_;
  runtime::ServiceServer<ls::GetState_RequestPubSubType, ls::GetState_ResponsePubSubType> get_state_;
};

std::vector<launch::RunningNode> one_node(const std::string& name) {
  std::vector<launch::RunningNode> nodes(1);
  nodes[0].spec.name = name;
  return nodes;
}

/// A driver in its own participant for one lossy node in another, under a fresh namespace.
struct LossyRig {
  explicit LossyRig(LossyNode::Loses loses)
      : ns("/" + test::fresh("driver_lossy")),
        server(ns + "/server"),
        client(ns + "/client"),
        node(server, ns + "/probe", loses),
        nodes(one_node("probe")),
        driver(client, ns, nodes) {}
  std::string ns;
  runtime::DdsParticipant server, client;
  LossyNode node;
  std::vector<launch::RunningNode> nodes;
  launch::LifecycleDriver driver;
};

}  // namespace

TEST(LifecycleDriver, ALostRequestIsSentAgainWhenTheNodeIsStillAtTheStart) {
  LossyRig rig(LossyNode::Loses::kFirstRequest);
  EXPECT_TRUE(rig.driver.transition(0, Transition::kConfigure));
  EXPECT_EQ(rig.node.requests(), 2);
  EXPECT_EQ(rig.node.state(), State::kInactive);
  EXPECT_FALSE(rig.driver.transition(0, Transition::kConfigure));  // a refusal is not sent again
  EXPECT_EQ(rig.node.requests(), 3);
}

TEST(LifecycleDriver, ALostReplyIsASuccessWhenTheNodeReachedTheGoal) {
  LossyRig rig(LossyNode::Loses::kReplies);
  EXPECT_TRUE(rig.driver.transition(0, Transition::kConfigure));
  EXPECT_TRUE(rig.driver.transition(0, Transition::kActivate));
  EXPECT_EQ(rig.node.requests(), 2);
  EXPECT_EQ(rig.node.state(), State::kActive);
}

// A lost request while get_state answers nothing (the stress tool's second cycle: the new node's
// services not yet matched, the crashed one's stale endpoints kept by the DDS lease): sent again
// after the first state check, not after get_state answers (10 s here; before, a request lost
// with get_state quiet until the deadline hung the stress tool for its 120 s).
TEST(LifecycleDriver, ALostRequestIsSentAgainWhenGetStateDoesNotAnswer) {
  LossyRig rig(LossyNode::Loses::kFirstRequestAndQuietState);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(rig.driver.transition(0, Transition::kConfigure));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(8));
  EXPECT_EQ(rig.node.requests(), 2);
  EXPECT_EQ(rig.node.state(), State::kInactive);
}

// Three requests lost in a row (discovery racing that long under load): sent a fourth time, at
// 8 s (before, the third send was the last and waited out the 120 s deadline unanswered).
TEST(LifecycleDriver, ALostRequestIsSentAgainHoweverManyAreLost) {
  LossyRig rig(LossyNode::Loses::kFirstRequests);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_TRUE(rig.driver.transition(0, Transition::kConfigure));
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_EQ(rig.node.requests(), LossyNode::kLostRequests + 1);
  EXPECT_EQ(rig.node.state(), State::kInactive);
}

// A node that serves late (its requests queued, get_state already "unconfigured") gets copies of
// the request at growing intervals (0, 2, 4 s before it serves at 6 s), serves the first, refuses
// the others, and comes up; the driver reads the success from its state.
TEST(LifecycleDriver, ANodeThatServesLateComesUpAfterAFewCopies) {
  LossyRig rig(LossyNode::Loses::kLateStart);
  const auto start = std::chrono::steady_clock::now();
  rig.node.start_late(start);
  EXPECT_TRUE(rig.driver.transition(0, Transition::kConfigure));
  EXPECT_GE(std::chrono::steady_clock::now() - start, LossyNode::kLateServe);
  EXPECT_EQ(rig.node.requests(), 3) << "sent at 0, 2 and 4 s; the next at 8 s finds it inactive";
  EXPECT_EQ(rig.node.state(), State::kInactive);
}
