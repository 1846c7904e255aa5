#include "snake_dc/runtime/ros_discovery_info.hpp"

#include <cstring>
#include <stdexcept>

#include "rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/qos.hpp"

namespace snake_dc::runtime {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

rmw_dds_common::msg::Gid to_gid(const rtps::GUID_t& guid) {
  rmw_dds_common::msg::Gid gid;
  static_assert(rtps::GuidPrefix_t::size + rtps::EntityId_t::size == 16);
  std::memcpy(gid.data().data(), guid.guidPrefix.value, rtps::GuidPrefix_t::size);
  std::memcpy(gid.data().data() + rtps::GuidPrefix_t::size, guid.entityId.value, rtps::EntityId_t::size);
  return gid;
}

rtps::GUID_t to_guid(const rmw_dds_common::msg::Gid& gid) {
  rtps::GUID_t guid;
  std::memcpy(guid.guidPrefix.value, gid.data().data(), rtps::GuidPrefix_t::size);
  std::memcpy(guid.entityId.value, gid.data().data() + rtps::GuidPrefix_t::size, rtps::EntityId_t::size);
  return guid;
}

RosDiscoveryInfo::RosDiscoveryInfo(DdsParticipant& participant, std::string node_namespace, std::string node_name)
    : participant_(participant), namespace_(std::move(node_namespace)), name_(std::move(node_name)) {
  auto* topic = participant.topic<rmw_dds_common::msg::ParticipantEntitiesInfoPubSubType>(kRosDiscoveryInfoTopic);
  publisher_ = participant.get()->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  writer_ = publisher_ ? publisher_->create_datawriter(topic, writer_qos(QosProfile::latched())) : nullptr;
  if (writer_ == nullptr)
    throw std::runtime_error(std::string("cannot create DDS writer on ") + kRosDiscoveryInfoTopic);
  std::lock_guard<std::mutex> lock(mutex_);
  publish();
}

RosDiscoveryInfo::~RosDiscoveryInfo() {
  publisher_->delete_datawriter(writer_);
  participant_.get()->delete_publisher(publisher_);
}

void RosDiscoveryInfo::add(const rtps::GUID_t& guid, bool is_writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  (is_writer ? writers_ : readers_).insert(guid);
  publish();
}

void RosDiscoveryInfo::remove(const rtps::GUID_t& guid) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (writers_.erase(guid) + readers_.erase(guid) > 0) publish();
}

rmw_dds_common::msg::ParticipantEntitiesInfo RosDiscoveryInfo::make_sample() const {
  rmw_dds_common::msg::ParticipantEntitiesInfo info;
  info.gid(to_gid(participant_.get()->guid()));
  rmw_dds_common::msg::NodeEntitiesInfo node;
  node.node_namespace(namespace_);
  node.node_name(name_);
  for (const auto& g : readers_) node.reader_gid_seq().push_back(to_gid(g));
  for (const auto& g : writers_) node.writer_gid_seq().push_back(to_gid(g));
  info.node_entities_info_seq().push_back(std::move(node));
  return info;
}

void RosDiscoveryInfo::publish() {
  auto info = make_sample();
  writer_->write(&info);
}

}  // namespace snake_dc::runtime
