#pragma once
/// A lifecycle node's DDS side (private to lifecycle_node.cpp): the ROS 2 lifecycle services
/// (change_state, get_state, get_available_states, get_available_transitions) and the
/// transition_event topic, and the latest /clock sample for use_sim_time.

#include <atomic>
#include <cstdint>

#include "builtin_interfaces/msg/Time.h"
#include "lifecycle_msgs/msg/TransitionEventPubSubTypes.h"
#include "lifecycle_msgs/srv/ChangeStatePubSubTypes.h"
#include "lifecycle_msgs/srv/GetAvailableStatesPubSubTypes.h"
#include "lifecycle_msgs/srv/GetAvailableTransitionsPubSubTypes.h"
#include "lifecycle_msgs/srv/GetStatePubSubTypes.h"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "snake_dc/runtime/lifecycle_node.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/service.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"

namespace snake_dc::runtime {

namespace lm = lifecycle_msgs::msg;
namespace ls = lifecycle_msgs::srv;

inline lm::State to_msg(State s) {
  lm::State m;
  m.id(static_cast<std::uint8_t>(s));
  m.label(label(s));
  return m;
}

inline lm::Transition to_msg(Transition t) {
  lm::Transition m;
  m.id(static_cast<std::uint8_t>(t));
  m.label(label(t));
  return m;
}

/// The latest /clock sample (use_sim_time).
class SimClock {
 public:
  SimClock(DdsParticipant& participant)
      : subscription_(participant, topic_to_dds("/clock"), QosProfile::sensor_data(),
                      [this](const rosgraph_msgs::msg::Clock& m, const auto&) { now_ns_.store(to_ns(m.clock())); }) {}
  std::int64_t now_ns() const { return now_ns_.load(); }

 private:
  std::atomic<std::int64_t> now_ns_{0};
  Subscription<rosgraph_msgs::msg::ClockPubSubType> subscription_;
};

class LifecycleEndpoints {
 public:
  explicit LifecycleEndpoints(LifecycleNode& node)
      : node_(node),
        // Transient local, the last ten: a reader that matches late (a launcher's monitor after it
        // respawned this node, which configured itself meanwhile) still hears them. ROS 2's
        // volatile readers match it as well (the writer offers more than they ask).
        events_(node.participant(), topic_to_dds(node.fqn() + "/transition_event"), QosProfile{true, true, 10}),
        change_state_(node.participant(), node.fqn() + "/change_state",
                      [this](const ls::ChangeState_Request& request, const RequestId& id) {
                        node_.enqueue_change_state(request.transition().id(), request.transition().label(),
                                                   [this, id](bool success) {
                                                     ls::ChangeState_Response reply;
                                                     reply.success(success);
                                                     change_state_.reply(id, reply);
                                                   });
                      }),
        get_state_(node.participant(), node.fqn() + "/get_state",
                   [this](const ls::GetState_Request&, const RequestId& id) {
                     ls::GetState_Response reply;
                     reply.current_state(to_msg(node_.state()));
                     get_state_.reply(id, reply);
                   }),
        get_available_states_(node.participant(), node.fqn() + "/get_available_states",
                              [this](const ls::GetAvailableStates_Request&, const RequestId& id) {
                                ls::GetAvailableStates_Response reply;
                                for (State s : all_states()) reply.available_states().push_back(to_msg(s));
                                get_available_states_.reply(id, reply);
                              }),
        get_available_transitions_(node.participant(), node.fqn() + "/get_available_transitions",
                                   [this](const ls::GetAvailableTransitions_Request&, const RequestId& id) {
                                     ls::GetAvailableTransitions_Response reply;
                                     for (const auto& d : available_transitions(node_.state())) {
                                       lm::TransitionDescription m;
                                       m.transition(to_msg(d.transition));
                                       m.start_state(to_msg(d.start));
                                       m.goal_state(to_msg(d.goal));
                                       reply.available_transitions().push_back(m);
                                     }
                                     get_available_transitions_.reply(id, reply);
                                   }) {}

  void publish_event(const TransitionDescription& edge) {
    lm::TransitionEvent event;
    event.timestamp(static_cast<std::uint64_t>(node_.now_ns()));
    event.transition(to_msg(edge.transition));
    event.start_state(to_msg(edge.start));
    event.goal_state(to_msg(edge.goal));
    events_.publish(event);
  }

  /// Requests dropped because they did not decode, over the five lifecycle services.
  std::uint64_t malformed_requests() const {
    return change_state_.malformed_requests() + get_state_.malformed_requests() +
           get_available_states_.malformed_requests() + get_available_transitions_.malformed_requests();
  }

 private:
  LifecycleNode& node_;
  Publisher<lm::TransitionEventPubSubType> events_;
  ServiceServer<ls::ChangeState_RequestPubSubType, ls::ChangeState_ResponsePubSubType> change_state_;
  ServiceServer<ls::GetState_RequestPubSubType, ls::GetState_ResponsePubSubType> get_state_;
  ServiceServer<ls::GetAvailableStates_RequestPubSubType, ls::GetAvailableStates_ResponsePubSubType>
      get_available_states_;
  ServiceServer<ls::GetAvailableTransitions_RequestPubSubType, ls::GetAvailableTransitions_ResponsePubSubType>
      get_available_transitions_;
};

}  // namespace snake_dc::runtime
