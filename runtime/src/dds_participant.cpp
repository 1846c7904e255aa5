#include "snake_dc/runtime/dds_participant.hpp"

#include "snake_dc/runtime/ros_discovery_info.hpp"
#include "snake_dc/runtime/serialized_type.hpp"

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <mutex>
#include <set>
#include <stdexcept>
#include <string>

#include "snake_dc/runtime/dds_security.hpp"
#include "snake_dc/runtime/udp_unless_shared_memory.hpp"

namespace snake_dc::runtime {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {
constexpr const char* kLoopback = "127.0.0.1";
constexpr std::uint32_t kInitialPeerRange = 32;  // participant ids probed on localhost

rtps::Locator_t loopback_locator(std::uint32_t port) {
  rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  rtps::IPLocator::setIPv4(locator, kLoopback);
  locator.port = port;
  return locator;
}

/// The integer in environment variable `name`, within [low, high]; `unset` when it is not set.
int integer_from_environment(const char* name, long low, long high, int unset) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return unset;
  char* end = nullptr;
  const long v = std::strtol(value, &end, 10);
  if (*end != '\0' || v < low || v > high)
    throw std::runtime_error(std::string(name) + ": expected an integer in [" + std::to_string(low) + ", " +
                             std::to_string(high) + "], got '" + value + "'");
  return static_cast<int>(v);
}

/// The ids of the process's live participants taken from the environment's (one per participant).
std::mutex environment_ids_mutex;
std::set<int> environment_ids_held;

}  // namespace

int domain_id_from_environment() { return integer_from_environment("ROS_DOMAIN_ID", 0, 232, 0); }

// Ports: 7400 + 250 domain + 10 + 2 id (+1) must stay inside the domain's 250.
int participant_id_from_environment() { return integer_from_environment(kParticipantIdVariable, 0, 119, -1); }

dds::DomainParticipantQos loopback_participant_qos(const std::string& name, bool shared_memory) {
  dds::DomainParticipantQos qos = dds::PARTICIPANT_QOS_DEFAULT;
  qos.name(name);
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back(kLoopback);
  udp->maxInitialPeersRange = kInitialPeerRange;
  if (shared_memory) {
    // Shared memory for the endpoints on this host, UDP for the rest (udp_unless_shared_memory.hpp).
    qos.transport().user_transports.push_back(
        std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>());
    qos.transport().user_transports.push_back(std::make_shared<UdpUnlessSharedMemoryDescriptor>(udp));
  } else {
    qos.transport().user_transports.push_back(udp);
  }
  auto& builtin = qos.wire_protocol().builtin;
  // Explicit unicast metatraffic on loopback and no multicast locator: discovery goes only to the
  // initial peers (port 0: every participant id's well-known port).
  builtin.metatrafficUnicastLocatorList.clear();
  builtin.metatrafficUnicastLocatorList.push_back(loopback_locator(0));
  builtin.metatrafficMulticastLocatorList.clear();
  builtin.initialPeersList.clear();
  builtin.initialPeersList.push_back(loopback_locator(0));
  qos.wire_protocol().default_multicast_locator_list.clear();
  // Short-lived tools (snakectl) reuse participant ids right after the previous one left; a
  // faster announcement period bounds how long rediscovery can take (default 3 s). Lease 20 s.
  builtin.discovery_config.leaseDuration_announcementperiod = eprosima::fastrtps::Duration_t(0, 500000000);
  return qos;
}

DdsParticipant::DdsParticipant(const std::string& name, ParticipantOptions options) {
  const int domain_id = options.domain_id;
  dds::DomainParticipantListener* listener = options.listener;
  auto* factory = dds::DomainParticipantFactory::get_instance();
  const char* profiles_file = std::getenv("SNAKE_DC_DDS_PROFILES_FILE");
  const char* profile = std::getenv("SNAKE_DC_DDS_PROFILE");
  dds::DomainParticipantQos qos;
  if (profiles_file != nullptr && *profiles_file != '\0') {
    if (profile == nullptr || *profile == '\0')
      throw std::runtime_error(
          "SNAKE_DC_DDS_PROFILES_FILE is set but SNAKE_DC_DDS_PROFILE (the participant profile name) is not");
    if (factory->load_XML_profiles_file(profiles_file) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(std::string("cannot load Fast DDS profiles from '") + profiles_file + "'");
    if (factory->get_participant_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error(std::string("no participant profile '") + profile + "' in '" + profiles_file + "'");
  } else {
    qos = loopback_participant_qos(name, options.shared_memory);
  }
  environment_id_ = HeldParticipantId(participant_id_from_environment());
  if (environment_id_.id >= 0) qos.wire_protocol().participant_id = environment_id_.id;
  // DDS Security when ROS_SECURITY_ENABLE=true (dds_security.hpp): on either profile.
  if (const auto enclave = security_enclave_from_environment(name)) apply_dds_security(qos, *enclave);
  for (const auto& transport : qos.transport().user_transports)
    if (const auto udp = std::dynamic_pointer_cast<UdpUnlessSharedMemoryDescriptor>(transport))
      udp_datagrams_received_ = udp->datagrams_received;
  // Everything but data_on_readers: with it the participant listener would take every reader's data.
  participant_ = factory->create_participant(static_cast<dds::DomainId_t>(domain_id), qos, listener,
                                             dds::StatusMask::all() >> dds::StatusMask::data_on_readers());
  if (participant_ == nullptr) throw std::runtime_error("Fast DDS refused to create participant " + name);
  if (participant_->register_content_filter_factory(kMinPeriodFilterClass, &min_period_filters_) !=
      ReturnCode_t::RETCODE_OK) {
    factory->delete_participant(participant_);
    throw std::runtime_error("Fast DDS refused the min-period content filter on participant " + name);
  }
}

DdsParticipant::~DdsParticipant() {
  if (participant_ == nullptr) return;
  discovery_info_.reset();
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

DdsParticipant::HeldParticipantId::HeldParticipantId(int first) {
  if (first < 0) return;
  std::lock_guard<std::mutex> lock(environment_ids_mutex);
  for (int candidate = first; candidate < first + kParticipantIdsPerProcess && id < 0; ++candidate)
    if (environment_ids_held.insert(candidate).second) id = candidate;
}

DdsParticipant::HeldParticipantId& DdsParticipant::HeldParticipantId::operator=(HeldParticipantId&& other) noexcept {
  std::swap(id, other.id);
  return *this;
}

DdsParticipant::HeldParticipantId::~HeldParticipantId() {
  if (id < 0) return;
  std::lock_guard<std::mutex> lock(environment_ids_mutex);
  environment_ids_held.erase(id);
}

std::uint64_t DdsParticipant::udp_datagrams_received() const {
  return udp_datagrams_received_ ? udp_datagrams_received_->load(std::memory_order_relaxed) : 0;
}

void DdsParticipant::announce_node(const std::string& ns, const std::string& name) {
  if (discovery_info_) throw std::logic_error("participant already announced a node");
  discovery_info_ = std::make_unique<RosDiscoveryInfo>(*this, ns.empty() ? "/" : ns, name);
}

void DdsParticipant::add_endpoint(const eprosima::fastrtps::rtps::GUID_t& guid, bool is_writer) {
  if (discovery_info_) discovery_info_->add(guid, is_writer);
}

void DdsParticipant::remove_endpoint(const eprosima::fastrtps::rtps::GUID_t& guid) {
  if (discovery_info_) discovery_info_->remove(guid);
}

dds::Topic* DdsParticipant::topic(const std::string& dds_name, const TypeFactory& factory) {
  std::lock_guard<std::mutex> lock(mutex_);
  dds::TypeSupport type(factory());
  const std::string type_name = type.get_type_name();
  auto known = types_.find(type_name);
  // One type name, one class per participant: a raw-CDR reader (SerializedType) on a topic first
  // made with the generated type would be handed samples decoded as that type, and the reverse.
  const auto raw = [](const dds::TypeSupport& t) { return dynamic_cast<const SerializedType*>(t.get()) != nullptr; };
  if (known != types_.end() && raw(known->second) != raw(type))
    throw std::runtime_error("DDS type " + type_name + " on " + dds_name + " is registered on participant " +
                             participant_->get_qos().name().to_string() +
                             (raw(type) ? " as the generated type" : " as raw CDR") +
                             ": raw and typed endpoints of one type need two participants");
  if (auto it = topics_.find(dds_name); it != topics_.end()) {
    if (it->second->get_type_name() != type_name)
      throw std::runtime_error("DDS topic " + dds_name + " has type " + it->second->get_type_name() + ", not " +
                               type_name);
    return it->second;
  }
  if (known == types_.end()) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
      throw std::runtime_error("cannot register DDS type " + type_name);
    known = types_.emplace(type_name, type).first;
  }
  dds::Topic* topic = participant_->create_topic(dds_name, type_name, dds::TOPIC_QOS_DEFAULT);
  if (topic == nullptr) throw std::runtime_error("cannot create DDS topic " + dds_name + " of type " + type_name);
  topics_.emplace(dds_name, topic);
  return topic;
}

dds::ContentFilteredTopic* DdsParticipant::min_period_topic(dds::Topic* topic, std::int64_t min_period_ns) {
  const std::string name = topic->get_name() + "/min_period_" + std::to_string(min_period_ns);
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = filtered_topics_.find(name); it != filtered_topics_.end()) return it->second;
  dds::ContentFilteredTopic* filtered = participant_->create_contentfilteredtopic(
      name, topic, min_period_expression(min_period_ns), {}, kMinPeriodFilterClass);
  if (filtered == nullptr) throw std::runtime_error("cannot create the min-period filtered topic " + name);
  filtered_topics_.emplace(name, filtered);
  return filtered;
}

}  // namespace snake_dc::runtime
