#include "snake_dc/launch/lifecycle_driver.hpp"

#include <iostream>

#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "snake_dc/runtime/child_process.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/service.hpp"

namespace snake_dc::launch {

using ChangeStateClient = runtime::ServiceClient<lifecycle_msgs::srv::ChangeState_RequestPubSubType,
                                                 lifecycle_msgs::srv::ChangeState_ResponsePubSubType>;

struct LifecycleDriver::Clients {
  std::vector<std::unique_ptr<ChangeStateClient>> change_state;  // per node; null for in-process
};

LifecycleDriver::LifecycleDriver(runtime::DdsParticipant& participant, const std::string& ns,
                                 std::vector<RunningNode>& nodes)
    : nodes_(nodes), clients_(std::make_unique<Clients>()) {
  for (const auto& n : nodes_)
    clients_->change_state.push_back(n.local ? nullptr
                                             : std::make_unique<ChangeStateClient>(
                                                   participant, runtime::node_fqn(ns, n.spec.name) + "/change_state"));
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
  const auto timeout =
      t == runtime::Transition::kDeactivate ? std::chrono::milliseconds(5000) : std::chrono::milliseconds(120000);
  auto reply = client.call(request, timeout, give_up);
  if (!reply) {
    explain();
    if (problem_.empty()) std::cerr << "snake_launch: no reply from " << n.spec.name << " to " << stage << std::endl;
  }
  return reply && reply->success();
}

bool LifecycleDriver::bring_up(std::size_t& failed, std::string& what, const std::function<void()>& between) {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    std::cout << "snake_launch: configure " << nodes_[i].spec.name << std::flush;
    const bool ok = transition(i, runtime::Transition::kConfigure);
    std::cout << (ok ? " ok" : " FAILED") << std::endl;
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
