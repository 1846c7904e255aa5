#pragma once
/// The ROS 2 graph's node layer: what rmw publishes on `ros_discovery_info` so that `ros2 node
/// list`, `ros2 node info` and every rmw's graph cache see nodes, not only topics.
///
/// One sample per participant (rmw_dds_common/msg/ParticipantEntitiesInfo, Jazzy): the
/// participant's GID and, for the node it holds, namespace, name and the GIDs of every reader and
/// writer it made (services included: that is how `ros2 node info` finds service servers).
/// Reliable, transient local, keep last 1 (rmw_dds_common's QoS), raw topic name (no "rt/").
/// A GID is the 16-byte RTPS GUID: 12-byte prefix then 4-byte entity id, as rmw_fastrtps copies it.

#include <fastdds/rtps/common/Guid.h>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>

#include <mutex>
#include <set>
#include <string>

#include "rmw_dds_common/msg/ParticipantEntitiesInfo.h"

namespace snake_dc::runtime {

class DdsParticipant;

/// DDS topic name of the graph's node layer.
inline constexpr const char* kRosDiscoveryInfoTopic = "ros_discovery_info";

/// The 16-byte ROS 2 GID of an RTPS GUID.
rmw_dds_common::msg::Gid to_gid(const eprosima::fastrtps::rtps::GUID_t& guid);
/// The RTPS GUID of a 16-byte ROS 2 GID.
eprosima::fastrtps::rtps::GUID_t to_guid(const rmw_dds_common::msg::Gid& gid);

/// Publishes one participant's ros_discovery_info sample, again whenever its endpoints change.
class RosDiscoveryInfo {
 public:
  RosDiscoveryInfo(DdsParticipant& participant, std::string node_namespace, std::string node_name);
  ~RosDiscoveryInfo();
  RosDiscoveryInfo(const RosDiscoveryInfo&) = delete;
  RosDiscoveryInfo& operator=(const RosDiscoveryInfo&) = delete;

  /// Lists an endpoint of the node (and republishes).
  void add(const eprosima::fastrtps::rtps::GUID_t& guid, bool is_writer);
  /// Forgets an endpoint of the node (and republishes).
  void remove(const eprosima::fastrtps::rtps::GUID_t& guid);

 private:
  rmw_dds_common::msg::ParticipantEntitiesInfo make_sample() const;  // caller holds mutex_
  void publish();                                                    // caller holds mutex_

  DdsParticipant& participant_;
  std::string namespace_, name_;
  std::mutex mutex_;
  std::set<eprosima::fastrtps::rtps::GUID_t> readers_, writers_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

}  // namespace snake_dc::runtime
