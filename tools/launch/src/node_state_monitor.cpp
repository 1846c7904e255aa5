#include "snake_dc/launch/node_state_monitor.hpp"

#include <chrono>
#include <iomanip>
#include <stdexcept>

#include "lifecycle_msgs/msg/TransitionEventPubSubTypes.h"
#include "snake_dc/runtime/lifecycle_state_machine.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"

namespace snake_dc::launch {

using runtime::State;
using EventSubscription = runtime::Subscription<lifecycle_msgs::msg::TransitionEventPubSubType>;

struct NodeStateMonitor::Subscriptions {
  std::vector<std::unique_ptr<EventSubscription>> events;
};

NodeStateMonitor::NodeStateMonitor(runtime::DdsParticipant& participant, const std::string& ns,
                                   const std::vector<RunningNode>& nodes, const std::string& csv_path)
    : csv_(csv_path), subscriptions_(std::make_unique<Subscriptions>()) {
  if (!csv_) throw std::runtime_error("cannot write '" + csv_path + "'");
  csv_ << "unix_time_s,node,transition,start,goal,sent_unix_time_s\n" << std::flush;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    names_.push_back(nodes[i].spec.name);
    counts_.push_back(0);
    active_at_.push_back(0);
  }
  for (std::size_t i = 0; i < nodes.size(); ++i)
    subscriptions_->events.push_back(std::make_unique<EventSubscription>(
        participant, runtime::topic_to_dds(runtime::node_fqn(ns, nodes[i].spec.name) + "/transition_event"),
        // Transient local: a respawned node's transitions, made before this reader matched its
        // new writer (it configures itself), come as the writer's history.
        runtime::QosProfile{true, true, 10},
        [this, i](const lifecycle_msgs::msg::TransitionEvent& e, const auto& info) {
          on_event(i, e.transition().id(), e.start_state().id(), e.goal_state().id(),
                   static_cast<double>(info.source_timestamp.to_ns()) * 1e-9);
        }));
}

NodeStateMonitor::~NodeStateMonitor() { subscriptions_.reset(); }

void NodeStateMonitor::on_event(std::size_t index, std::uint8_t transition, std::uint8_t start, std::uint8_t goal,
                                double sent) {
  const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  std::lock_guard<std::mutex> lock(mutex_);
  ++counts_[index];
  csv_ << std::fixed << std::setprecision(6) << now << "," << names_[index] << ","
       << runtime::label(static_cast<runtime::Transition>(transition)) << ","
       << runtime::label(static_cast<State>(start)) << "," << runtime::label(static_cast<State>(goal)) << "," << sent
       << "\n"
       << std::flush;
  if (goal == static_cast<std::uint8_t>(State::kErrorProcessing)) faults_.push_back(index);
  if (goal == static_cast<std::uint8_t>(State::kActive)) active_at_[index] = counts_[index];
}

std::optional<std::size_t> NodeStateMonitor::next_fault() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (faults_.empty()) return std::nullopt;
  const std::size_t index = faults_.front();
  faults_.pop_front();
  return index;
}

std::size_t NodeStateMonitor::events_from(std::size_t index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return counts_.at(index);
}

bool NodeStateMonitor::active_after(std::size_t index, std::size_t events) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return active_at_.at(index) > events;
}

}  // namespace snake_dc::launch
