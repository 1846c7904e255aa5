#pragma once
// snakectl's view of the ROS 2 graph (thread safe): participants and endpoints from Fast DDS
// discovery, nodes from ros_discovery_info, as an rmw's graph cache holds them.

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <optional>

#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "rmw_dds_common/msg/ParticipantEntitiesInfo.h"
#include "snake_dc/runtime/ros_discovery_info.hpp"
#include "snake_dc/security/security_policy.hpp"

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
  /// A node's endpoint: DDS topic and type.
  struct NodeEndpoint {
    std::string topic, type;
  };
  /// A ROS 2 node as ros_discovery_info announces it, with its endpoints resolved.
  struct Node {
    std::string fqn;
    std::vector<NodeEndpoint> readers, writers;
  };
  void on_participant_discovery(fdds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(mutex_);
    std::ostringstream key;
    key << info.info.m_guid.guidPrefix;
    if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT) {
      participants_[key.str()] = info.info.m_participantName.to_string();
      names_[info.info.m_guid.guidPrefix] = info.info.m_participantName.to_string();
    } else if (info.status == rtps::ParticipantDiscoveryInfo::REMOVED_PARTICIPANT ||
               info.status == rtps::ParticipantDiscoveryInfo::DROPPED_PARTICIPANT) {
      participants_.erase(key.str());
      names_.erase(info.info.m_guid.guidPrefix);
      nodes_.erase(info.info.m_guid.guidPrefix);
    }
  }
  /// One ros_discovery_info sample: the participant's nodes, replacing what it said before.
  void on_discovery_info(const rmw_dds_common::msg::ParticipantEntitiesInfo& info) {
    std::lock_guard<std::mutex> lock(mutex_);
    nodes_[runtime::to_guid(info.gid()).guidPrefix] = info.node_entities_info_seq();
  }
  /// The nodes announced, by fully qualified name, endpoints resolved through discovery.
  std::map<std::string, Node> nodes() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::map<std::string, Node> out;
    for (const auto& [prefix, list] : nodes_) {
      for (const auto& n : list) {
        Node node;
        const std::string ns = n.node_namespace().to_string();
        node.fqn = (ns == "/" ? "" : ns) + "/" + n.node_name().to_string();
        auto resolve = [&](const auto& gids, std::vector<NodeEndpoint>& into) {
          for (const auto& g : gids)
            if (auto it = endpoints_.find(runtime::to_guid(g)); it != endpoints_.end()) into.push_back(it->second);
        };
        resolve(n.reader_gid_seq(), node.readers);
        resolve(n.writer_gid_seq(), node.writers);
        out[node.fqn] = std::move(node);
      }
    }
    return out;
  }
  /// What each participant was seen to run, by enclave (its name, made absolute, as the runtime
  /// chooses enclaves): its announced nodes with their endpoints, or, for a participant that
  /// announces none (snake_launch), itself as one node. Participants named `exclude` are left out.
  std::map<std::string, std::vector<security::ObservedNode>> observed_graph(const std::string& exclude) {
    std::lock_guard<std::mutex> lock(mutex_);
    std::map<std::string, std::vector<security::ObservedNode>> out;
    auto topics = [&](const auto& gids, std::vector<std::string>& into) {
      for (const auto& g : gids)
        if (auto it = endpoints_.find(runtime::to_guid(g)); it != endpoints_.end()) into.push_back(it->second.topic);
    };
    for (const auto& [prefix, name] : names_) {
      if (name == exclude) continue;
      const std::string enclave = name.front() == '/' ? name : "/" + name;
      auto& list = out[enclave];
      auto announced = nodes_.find(prefix);
      if (announced != nodes_.end() && !announced->second.empty()) {
        for (const auto& n : announced->second) {
          const std::string ns = n.node_namespace().to_string();
          security::ObservedNode node{(ns == "/" ? "" : ns) + "/" + n.node_name().to_string(), {}, {}};
          topics(n.reader_gid_seq(), node.reader_topics);
          topics(n.writer_gid_seq(), node.writer_topics);
          list.push_back(std::move(node));
        }
        continue;
      }
      security::ObservedNode self{enclave, {}, {}};
      for (const auto& [guid, e] : endpoints_)
        if (guid.guidPrefix == prefix) (kinds_[guid] ? self.writer_topics : self.reader_topics).push_back(e.topic);
      list.push_back(std::move(self));
    }
    return out;
  }
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    std::lock_guard<std::mutex> lock(mutex_);
    endpoints_[info.info.guid()] = {info.info.topicName().to_string(), info.info.typeName().to_string()};
    kinds_[info.info.guid()] = true;
    writers_[info.info.topicName().to_string()].push_back(
        {info.info.typeName().to_string(), info.info.m_qos.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS,
         info.info.m_qos.m_durability.kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS});
  }
  void on_subscriber_discovery(fdds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
    std::lock_guard<std::mutex> lock(mutex_);
    endpoints_[info.info.guid()] = {info.info.topicName().to_string(), info.info.typeName().to_string()};
    kinds_[info.info.guid()] = false;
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
  std::map<rtps::GUID_t, NodeEndpoint> endpoints_;
  std::map<rtps::GUID_t, bool> kinds_;               // true: a writer
  std::map<rtps::GuidPrefix_t, std::string> names_;  // participant names by GUID prefix
  std::map<rtps::GuidPrefix_t, std::vector<rmw_dds_common::msg::NodeEntitiesInfo>> nodes_;
};

}  // namespace snake_dc::tools
