#pragma once
/// A publisher that writes only while its node is active and drops (and counts) every other write,
/// as rclcpp's LifecyclePublisher: a component's outputs stop with deactivate without a flag of
/// its own.

#include <atomic>
#include <cstdint>

#include "snake_dc/runtime/lifecycle_node.hpp"
#include "snake_dc/runtime/publisher.hpp"

namespace snake_dc::runtime {

template <class PubSubType>
class LifecyclePublisher {
 public:
  using Message = typename PubSubType::type;

  /// A writer on `dds_topic` of `node`'s participant; `node` must outlive it.
  LifecyclePublisher(LifecycleNode& node, const std::string& dds_topic, const QosProfile& qos)
      : node_(node), publisher_(node.participant(), dds_topic, qos) {}

  /// Sends one sample if the node is active; false (and counted) otherwise or when Fast DDS refused it.
  bool publish(const Message& message) {
    if (node_.state() != State::kActive) {
      ++dropped_;
      return false;
    }
    return publisher_.publish(message);
  }
  /// Writes dropped because the node was not active.
  std::uint64_t dropped() const { return dropped_.load(); }
  int matched() const { return publisher_.matched(); }

 private:
  const LifecycleNode& node_;
  Publisher<PubSubType> publisher_;
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace snake_dc::runtime
