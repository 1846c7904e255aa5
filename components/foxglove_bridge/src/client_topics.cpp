#include "client_topics.hpp"

#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "sensor_msgs/msg/JoyPubSubTypes.h"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/service_wire.hpp"
#include "snake_msgs/msg/GaitCommandPubSubTypes.h"

namespace snake_dc::foxglove {

using namespace snake_dc::runtime;

namespace {

template <class PST>
struct TypedClientTopic : ClientTopic {
  TypedClientTopic(DdsParticipant& p, const std::string& topic, const QosProfile& qos)
      : publisher(p, topic_to_dds(topic), qos) {}
  bool publish(const std::vector<std::uint8_t>& cdr) override {
    typename PST::type message;
    if (!decode_cdr(cdr, message, nullptr)) return false;
    return publisher.publish(message);
  }
  Publisher<PST> publisher;
};

}  // namespace

const std::map<std::string, ClientTopicKind>& client_topic_kinds() {
  static const std::map<std::string, ClientTopicKind> kinds = {
      {"cmd_vel",
       {"geometry_msgs/msg/Twist",
        [](DdsParticipant& p, const std::string& t) -> std::unique_ptr<ClientTopic> {
          return std::make_unique<TypedClientTopic<geometry_msgs::msg::TwistPubSubType>>(
              p, t, QosProfile::reliable_default());
        }}},
      {"gait",
       {"snake_msgs/msg/GaitCommand",
        [](DdsParticipant& p, const std::string& t) -> std::unique_ptr<ClientTopic> {
          return std::make_unique<TypedClientTopic<snake_msgs::msg::GaitCommandPubSubType>>(p, t,
                                                                                            QosProfile::latched());
        }}},
      {"goal_pose",  // RViz's "2D Goal Pose", the page's double click
       {"geometry_msgs/msg/PoseStamped",
        [](DdsParticipant& p, const std::string& t) -> std::unique_ptr<ClientTopic> {
          return std::make_unique<TypedClientTopic<geometry_msgs::msg::PoseStampedPubSubType>>(
              p, t, QosProfile::reliable_default());
        }}},
      {"joy", {"sensor_msgs/msg/Joy", [](DdsParticipant& p, const std::string& t) -> std::unique_ptr<ClientTopic> {
                 return std::make_unique<TypedClientTopic<sensor_msgs::msg::JoyPubSubType>>(
                     p, t, QosProfile::reliable_default());
               }}}};
  return kinds;
}

}  // namespace snake_dc::foxglove
