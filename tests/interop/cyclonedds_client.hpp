#pragma once
// A ROS 2 graph client on Cyclone DDS, written for the tests the way rmw_cyclonedds talks: the
// independent DDS stack that checks what snake_dc's Fast DDS components put on the wire. Types
// come from ros2_wire_cyclonedds.idl (idlc), not from the project's own IDL.

#include <dds/dds.h>

#include <chrono>
#include <cstring>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "ros2_wire_cyclonedds.h"

namespace snake_dc::test {

/// A 16-byte DDS GUID (Cyclone's dds_guid_t or a ROS 2 Gid), comparable.
using Guid = std::array<std::uint8_t, 16>;

inline Guid to_guid(const std::uint8_t* bytes) {
  Guid g;
  std::memcpy(g.data(), bytes, 16);
  return g;
}

/// A Cyclone DDS participant on loopback only (no multicast, unicast peers on 127.0.0.1).
class CycloneParticipant {
 public:
  explicit CycloneParticipant(dds_domainid_t domain) {
    const std::string config =
        "<CycloneDDS><Domain Id=\"any\"><General><Interfaces><NetworkInterface address=\"127.0.0.1\"/>"
        "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
        "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>60</MaxAutoParticipantIndex>"
        "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>";
    domain_ = dds_create_domain(domain, config.c_str());
    if (domain_ < 0) throw std::runtime_error(std::string("dds_create_domain: ") + dds_strretcode(domain_));
    participant_ = dds_create_participant(domain, nullptr, nullptr);
    if (participant_ < 0)
      throw std::runtime_error(std::string("dds_create_participant: ") + dds_strretcode(participant_));
  }
  ~CycloneParticipant() { dds_delete(domain_); }
  CycloneParticipant(const CycloneParticipant&) = delete;
  CycloneParticipant& operator=(const CycloneParticipant&) = delete;
  dds_entity_t get() const { return participant_; }

 private:
  dds_entity_t domain_ = 0;
  dds_entity_t participant_ = 0;
};

/// Reliable keep-all XCDR1 QoS, as rmw_cyclonedds gives service endpoints; transient local optional.
inline dds_qos_t* reliable_qos(bool transient_local = false) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, DDS_LENGTH_UNLIMITED);
  if (transient_local) dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &xcdr1);
  return q;
}

/// Takes every sample of `reader` now, calling `f` on each valid one.
template <class T>
void take_all(dds_entity_t reader, const std::function<void(const T&)>& f) {
  void* samples[16] = {nullptr};
  dds_sample_info_t infos[16];
  for (;;) {
    const int n = dds_take(reader, samples, infos, 16, 16);
    if (n <= 0) return;
    for (int i = 0; i < n; ++i)
      if (infos[i].valid_data) f(*static_cast<const T*>(samples[i]));
    dds_return_loan(reader, samples, n);
  }
}

/// One ROS 2 service called the rmw_cyclonedds way: header {client id, sequence} first, and the
/// reply found by the same header. Request and Response are the idlc structs with that header.
template <class Request, class Response>
class CycloneServiceClient {
 public:
  CycloneServiceClient(dds_entity_t participant, const std::string& service, const dds_topic_descriptor_t* request,
                       const dds_topic_descriptor_t* response, std::uint64_t client_id)
      : client_id_(client_id) {
    dds_qos_t* q = reliable_qos();
    const dds_entity_t rq =
        dds_create_topic(participant, request, ("rq" + service + "Request").c_str(), nullptr, nullptr);
    const dds_entity_t rr =
        dds_create_topic(participant, response, ("rr" + service + "Reply").c_str(), nullptr, nullptr);
    writer_ = dds_create_writer(participant, rq, q, nullptr);
    reader_ = dds_create_reader(participant, rr, q, nullptr);
    dds_delete_qos(q);
    if (rq < 0 || rr < 0 || writer_ < 0 || reader_ < 0) throw std::runtime_error("cannot create service " + service);
  }

  /// True once a server's request reader and reply writer matched us (then a settle delay, as a
  /// volatile server reader that matched us after the write would drop the request).
  bool wait_for_service(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      dds_publication_matched_status_t pub;
      dds_subscription_matched_status_t sub;
      dds_get_publication_matched_status(writer_, &pub);
      dds_get_subscription_matched_status(reader_, &sub);
      if (pub.current_count > 0 && sub.current_count > 0) break;
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    return true;
  }

  /// Writes `request` with our header and hands the matching reply to `on_reply`; false on timeout.
  bool call(Request& request, const std::function<void(const Response&)>& on_reply,
            std::chrono::milliseconds timeout = std::chrono::milliseconds(5000)) {
    request.client_id = client_id_;
    request.sequence_number = ++sequence_;
    if (dds_write(writer_, &request) < 0) return false;
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    bool got = false;
    while (!got && std::chrono::steady_clock::now() < deadline) {
      take_all<Response>(reader_, [&](const Response& r) {
        if (r.client_id == client_id_ && r.sequence_number == sequence_ && !got) {
          on_reply(r);
          got = true;
        }
      });
      if (!got) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return got;
  }

 private:
  std::uint64_t client_id_;
  std::int64_t sequence_ = 0;
  dds_entity_t writer_ = 0;
  dds_entity_t reader_ = 0;
};

}  // namespace snake_dc::test
