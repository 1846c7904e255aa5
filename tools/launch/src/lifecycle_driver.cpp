#include "snake_dc/launch/lifecycle_driver.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>

#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "lifecycle_msgs/srv/GetStatePubSubTypes.h"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/service.hpp"

namespace snake_dc::launch {

using ChangeStateClient = runtime::ServiceClient<lifecycle_msgs::srv::ChangeState_RequestPubSubType,
                                                 lifecycle_msgs::srv::ChangeState_ResponsePubSubType>;
using GetStateClient = runtime::ServiceClient<lifecycle_msgs::srv::GetState_RequestPubSubType,
                                              lifecycle_msgs::srv::GetState_ResponsePubSubType>;

namespace {

/// How long a send goes unanswered before the node's state is asked (and the request sent again
/// if it was lost): kStateCheck for the first two sends, then twice as long for each, up to
/// kLongestCheck, so a node slow to serve gets a few copies of the request, not one every 2 s.
constexpr auto kStateCheck = std::chrono::seconds(2);
constexpr auto kLongestCheck = std::chrono::seconds(16);

}  // namespace

struct LifecycleDriver::Clients {
  // Per node; null for in-process nodes.
  std::vector<std::unique_ptr<ChangeStateClient>> change_state;
  std::vector<std::unique_ptr<GetStateClient>> get_state;
};

LifecycleDriver::LifecycleDriver(runtime::DdsParticipant& participant, const std::string& ns,
                                 std::vector<RunningNode>& nodes)
    : nodes_(nodes), clients_(std::make_unique<Clients>()) {
  for (const auto& n : nodes_) {
    const std::string fqn = runtime::node_fqn(ns, n.spec.name);
    clients_->change_state.push_back(n.local ? nullptr
                                             : std::make_unique<ChangeStateClient>(participant, fqn + "/change_state"));
    clients_->get_state.push_back(n.local ? nullptr
                                          : std::make_unique<GetStateClient>(participant, fqn + "/get_state"));
  }
}

std::optional<runtime::State> LifecycleDriver::state_of(std::size_t index) {
  auto& client = *clients_->get_state.at(index);
  if (!client.wait_for_service(std::chrono::milliseconds(200))) return std::nullopt;
  const auto reply = client.call({}, std::chrono::milliseconds(500));
  if (!reply) return std::nullopt;
  return static_cast<runtime::State>(reply->current_state().id());
}

LifecycleDriver::~LifecycleDriver() = default;

bool LifecycleDriver::transition(std::size_t index, runtime::Transition t) {
  RunningNode& n = nodes_.at(index);
  problem_.clear();
  if (n.local) {
    const auto r = n.local->trigger(t);
    return r.accepted && r.callback_return == runtime::CallbackReturn::kSuccess;
  }
  const std::string stage = std::string(runtime::label(t));
  std::optional<std::string> ended;
  auto give_up = [&] {
    if (stop_ && *stop_) return true;
    ended = runtime::child_ended(n.pid);
    return ended.has_value();
  };
  auto explain = [&] {
    if (ended)
      problem_ = "died during " + stage + ": " + *ended + " (log: " + n.log + ")";
    else if (stop_ && *stop_)
      problem_ = "interrupted during " + stage;
  };
  auto& client = *clients_->change_state.at(index);
  const auto service_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!client.wait_for_service(std::chrono::milliseconds(50))) {
    if (give_up() || std::chrono::steady_clock::now() >= service_deadline) {
      explain();
      return false;
    }
  }
  lifecycle_msgs::srv::ChangeState_Request request;
  request.transition().id(static_cast<std::uint8_t>(t));
  // Configure may load a world; deactivation must not hold up shutdown (SIGTERM follows).
  const auto deadline =
      std::chrono::steady_clock::now() +
      (t == runtime::Transition::kDeactivate ? std::chrono::milliseconds(5000) : std::chrono::milliseconds(120000));
  // A request or its reply can be lost to discovery racing under load (a server that has not yet
  // matched us). Unanswered for a while, the node's state says which: at the goal, the reply was
  // lost; still at the start or no answer at all, the request was (sent again, until the
  // deadline: under load three sends were not always enough); in the transition state, it
  // works. A node slow to serve (a sanitized build, a loaded host) gets the copies too and
  // refuses those after the first it serves: handled below.
  const auto edge = runtime::when_it_succeeds(t);
  enum class Seen { kNothing, kReached, kNotReceived } seen = Seen::kNothing;
  bool quiet = false;  // the last state check had no answer
  auto check_every = kStateCheck;
  for (int send = 1;; ++send) {
    if (send > 2) check_every = std::min(2 * check_every, kLongestCheck);
    const auto sent = std::chrono::steady_clock::now();
    auto next_check = sent + check_every;
    auto give_up_or_seen = [&] {
      if (give_up()) return true;
      if (!edge || std::chrono::steady_clock::now() < next_check) return false;
      next_check = std::chrono::steady_clock::now() + check_every;
      const auto state = state_of(index);
      quiet = !state;
      if (state == edge->goal) seen = Seen::kReached;
      // No answer is taken as not received too: a new process whose services have not matched
      // ours yet, beside a crashed one's endpoints the DDS lease keeps (a request sent to those
      // is lost, and so is a get_state).
      if (!state || state == edge->start) seen = Seen::kNotReceived;
      return seen != Seen::kNothing;
    };
    seen = Seen::kNothing;
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - sent);
    if (left <= std::chrono::milliseconds(0)) break;
    const auto reply = client.call(request, left, give_up_or_seen);
    // A refusal can be the answer to a later send when an earlier one arrived late and succeeded.
    if (reply && (reply->success() || send == 1)) return reply->success();
    if (reply || seen == Seen::kReached) {
      if (edge && (seen == Seen::kReached || state_of(index) == edge->goal)) {
        warn(n.spec.name + " reached " + std::string(runtime::label(edge->goal)) +
             (reply ? " on an earlier send of " + stage + " (this one refused)"
                    : " but its reply to " + stage + " was lost"));
        return true;
      }
      return false;
    }
    if (seen != Seen::kNotReceived) break;
    warn(n.spec.name + " did not receive " + stage + " (" +
         (quiet ? std::string("no answer to get_state") : "still " + std::string(runtime::label(edge->start))) +
         " after " + std::to_string(check_every.count()) + " s): sent again");
  }
  explain();
  if (problem_.empty()) warn("no reply from " + n.spec.name + " to " + stage);
  return false;
}

void LifecycleDriver::warn(const std::string& text) {
  if (line_open_) std::cout << std::endl;
  line_open_ = false;
  std::cerr << "snake_launch: " << text << std::endl;
}

bool LifecycleDriver::bring_up(std::size_t& failed, std::string& what, const std::function<void()>& between) {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    std::cout << "snake_launch: configure " << nodes_[i].spec.name << std::flush;
    line_open_ = true;
    const bool ok = transition(i, runtime::Transition::kConfigure);
    // The line's end, or the whole line again when a warning came between.
    if (!line_open_) std::cout << "snake_launch: configure " << nodes_[i].spec.name;
    std::cout << (ok ? " ok" : " FAILED") << std::endl;
    line_open_ = false;
    if (!ok) {
      failed = i;
      what = problem_.empty() ? "failed to configure" : problem_;
      return false;
    }
  }
  if (between) between();
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    if (!transition(i, runtime::Transition::kActivate)) {
      failed = i;
      what = problem_.empty() ? "failed to activate" : problem_;
      return false;
    }
  }
  return true;
}

void LifecycleDriver::deactivate_all() {
  for (std::size_t i = 0; i < nodes_.size(); ++i) transition(i, runtime::Transition::kDeactivate);
}

}  // namespace snake_dc::launch
