#pragma once
// snakectl's view of the DDS graph, filled by Fast DDS discovery callbacks (thread safe).

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace snake_dc::tools {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

/// Collects the participants and endpoints Fast DDS discovery reports (the ROS 2 graph as snakectl
/// lists it: node names, topics with their types and QoS).
class GraphDiscovery : public fdds::DomainParticipantListener {
 public:
  struct Endpoint {
    std::string type;
    bool reliable;
    bool transient_local;
  };
  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex_);
    std::ostringstream key;
    key << info.info.m_guid.guidPrefix;
    if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT)
      participants_[key.str()] = info.info.m_participantName.to_string();
    else if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
             info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT)
      participants_.erase(key.str());
  }
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    std::lock_guard<std::mutex> lock(mutex_);
    writers_[info.info.topicName().to_string()].push_back(
        {info.info.typeName().to_string(),
         info.info.m_qos.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS,
         info.info.m_qos.m_durability.kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS});
  }
  void on_subscriber_discovery(fdds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
    std::lock_guard<std::mutex> lock(mutex_);
    readers_[info.info.topicName().to_string()] = info.info.typeName().to_string();
  }
  std::set<std::string> participant_names() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::set<std::string> names;
    for (const auto& [k, v] : participants_) names.insert(v);
    return names;
  }
  std::map<std::string, std::string> topics() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::map<std::string, std::string> out(readers_.begin(), readers_.end());
    for (const auto& [topic, list] : writers_) out[topic] = list.front().type;
    return out;
  }
  std::vector<Endpoint> writers(const std::string& dds_topic) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = writers_.find(dds_topic);
    return it == writers_.end() ? std::vector<Endpoint>{} : it->second;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::string> participants_;
  std::map<std::string, std::vector<Endpoint>> writers_;
  std::map<std::string, std::string> readers_;
};

}  // namespace snake_dc::tools
