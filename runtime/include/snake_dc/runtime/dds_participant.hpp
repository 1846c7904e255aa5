#pragma once
/// One Fast DDS participant per process part, on the loopback-only default profile.
///
/// Default (always, unless opted out): shared memory, and UDPv4 restricted to 127.0.0.1 for the
/// peers shared memory cannot reach (udp_unless_shared_memory.hpp), no
/// multicast locators, unicast initial peers on 127.0.0.1 for participant ids 0..31. Nothing leaves
/// this machine. Opt-in multi-host: set SNAKE_DC_DDS_PROFILES_FILE to a Fast DDS XML file (for
/// example config/dds/multi_host.xml) and SNAKE_DC_DDS_PROFILE to the participant profile name.
/// Either profile is secured (DDS Security) when ROS_SECURITY_ENABLE=true: dds_security.hpp.

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "snake_dc/runtime/min_period_filter.hpp"

namespace snake_dc::runtime {

class RosDiscoveryInfo;

/// DDS domain id: ROS_DOMAIN_ID when set (0..232), else 0.
int domain_id_from_environment();

/// The first of the process's participant ids: SNAKE_DC_DDS_PARTICIPANT_ID when set (0..119), else
/// -1 (Fast DDS takes the lowest free one). The launcher sets it for every process it starts, so
/// that none takes over the shared-memory port of one that crashed (launch::ParticipantIds says
/// why). A process's participants take the ids from it up, kParticipantIdsPerProcess of them (the
/// bridge has two), one not held by another of its live participants; beyond those Fast DDS
/// picks. Fast DDS moves up from an id whose ports are taken.
int participant_id_from_environment();
/// The environment variable participant_id_from_environment() reads.
inline constexpr const char* kParticipantIdVariable = "SNAKE_DC_DDS_PARTICIPANT_ID";
/// Participant ids a process owns from participant_id_from_environment() up.
inline constexpr int kParticipantIdsPerProcess = 2;

/// Participant QoS of the loopback-only default profile (see the file comment). Without shared
/// memory only UDP on 127.0.0.1 is used: short-lived tools take that, since a shared-memory port
/// reused right after its last owner exited can stall discovery for seconds (Fast DDS 2.9).
eprosima::fastdds::dds::DomainParticipantQos loopback_participant_qos(const std::string& name,
                                                                      bool shared_memory = true);

/// How a DdsParticipant is created.
struct ParticipantOptions {
  int domain_id = domain_id_from_environment();
  bool shared_memory = true;  ///< false for short-lived tools (see loopback_participant_qos)
  eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr;  ///< discovery callbacks
};

/// Owns a DomainParticipant and the topics and types registered on it.
class DdsParticipant {
 public:
  /// Creates the participant (loopback profile unless the opt-in variables are set). Throws
  /// std::runtime_error when Fast DDS refuses.
  explicit DdsParticipant(const std::string& name, ParticipantOptions options = {});
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }

  /// Makes this participant ROS 2 node `ns`/`name` in the graph: publishes ros_discovery_info
  /// with every endpoint made afterwards (ros_discovery_info.hpp). Once, before any endpoint.
  void announce_node(const std::string& ns, const std::string& name);
  /// Publisher and Subscription report their endpoints here (listed when a node is announced).
  void add_endpoint(const eprosima::fastrtps::rtps::GUID_t& guid, bool is_writer);
  void remove_endpoint(const eprosima::fastrtps::rtps::GUID_t& guid);

  /// The topic `dds_name` of the type behind `PubSubType` (registered once, shared).
  template <class PubSubType>
  eprosima::fastdds::dds::Topic* topic(const std::string& dds_name) {
    return topic(dds_name, []() -> eprosima::fastdds::dds::TopicDataType* { return new PubSubType(); });
  }
  /// Makes the type (when no type of its name is registered yet).
  using TypeFactory = std::function<eprosima::fastdds::dds::TopicDataType*()>;
  /// The topic `dds_name` of the type `factory` makes (types known only at run time: a recorder's).
  eprosima::fastdds::dds::Topic* topic(const std::string& dds_name, const TypeFactory& factory);
  /// `topic` for a reader that takes at most one sample per `min_period_ns` (min_period_filter.hpp;
  /// made once per topic and period, shared).
  eprosima::fastdds::dds::ContentFilteredTopic* min_period_topic(eprosima::fastdds::dds::Topic* topic,
                                                                 std::int64_t min_period_ns);
  /// Samples this participant's writers (or filtered readers) held back from a min-period reader.
  std::uint64_t min_period_refused() const { return min_period_filters_.refused(); }
  /// UDP datagrams received since creation, when the loopback profile's shared memory is on (else 0:
  /// not counted). Peers on this host send by shared memory (udp_unless_shared_memory.hpp).
  std::uint64_t udp_datagrams_received() const;

 private:
  /// One of the process's ids from participant_id_from_environment(), held while it lives (-1: none).
  struct HeldParticipantId {
    int id = -1;
    HeldParticipantId() = default;
    /// The first id from `first` up no live participant of the process holds.
    explicit HeldParticipantId(int first);
    HeldParticipantId& operator=(HeldParticipantId&& other) noexcept;
    ~HeldParticipantId();
  };
  HeldParticipantId environment_id_;  // before participant_: released after it is deleted
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  std::unique_ptr<RosDiscoveryInfo> discovery_info_;
  std::mutex mutex_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::map<std::string, eprosima::fastdds::dds::TypeSupport> types_;
  std::map<std::string, eprosima::fastdds::dds::ContentFilteredTopic*> filtered_topics_;
  std::shared_ptr<std::atomic<std::uint64_t>> udp_datagrams_received_;  // the transport's counter
  MinPeriodFilterFactory min_period_filters_;  // registered on participant_, deleted in ~DdsParticipant before it
};

}  // namespace snake_dc::runtime
