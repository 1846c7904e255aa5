#pragma once
/// ROS 2 services over DDS request/reply topics, answering both ROS 2 wire formats:
/// - rmw_fastrtps (Humble, Jazzy): the client writes a request whose related_sample_identity
///   carries its reply reader's GUID; the reply has related_sample_identity = {that GUID (or the
///   request writer's), request sequence number}; the client keeps replies that match.
/// - rmw_cyclonedds: no related_sample_identity; the request starts with {client id, sequence}
///   (service_wire.hpp), which the reply repeats; the client keeps replies with its id.
/// A server tells them apart by the related_sample_identity: rmw_fastrtps always sets it,
/// rmw_cyclonedds never does. A client speaks the format it is given.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/serialized_type.hpp"
#include "snake_dc/runtime/service_wire.hpp"
#include "snake_dc/runtime/subscription.hpp"

namespace snake_dc::runtime {

/// Which rmw's service wire format a client speaks.
enum class ServiceFormat { kFastrtps, kCyclonedds };

/// Identity of one request, kept by a server to send its reply later.
struct RequestId {
  eprosima::fastrtps::rtps::SampleIdentity identity;  ///< rmw_fastrtps: what the reply relates to
  std::optional<CycloneRequestHeader> cyclone;        ///< rmw_cyclonedds: the header to echo
};

template <class RequestPST, class ReplyPST>
class ServiceServer {
 public:
  using Request = typename RequestPST::type;
  using Reply = typename ReplyPST::type;
  /// Called on the DDS listener thread; answer with reply(id, ...) now or later from any thread.
  using Handler = std::function<void(const Request&, const RequestId&)>;

  ServiceServer(DdsParticipant& participant, const std::string& ros_service, Handler handler)
      : handler_(std::move(handler)),
        replies_(participant, service_reply_to_dds(ros_service), QosProfile::services()),
        requests_(participant, service_request_to_dds(ros_service), QosProfile::services(),
                  [this](const SerializedSample& sample, const eprosima::fastdds::dds::SampleInfo& info) {
                    on_request(sample, info);
                  }) {}

  /// Sends the reply to request `id`, in the format the request came in. First waits (up to
  /// kReplyMatch) until the reply writer has matched as many readers as the request reader has
  /// writers: a request can arrive before this server has discovered the client's reply reader,
  /// and a reply written then is lost (rmw_fastrtps and rmw_cyclonedds wait likewise).
  bool reply(const RequestId& id, const Reply& reply) {
    const auto match_deadline = std::chrono::steady_clock::now() + kReplyMatch;
    while (replies_.matched() < requests_.matched() && std::chrono::steady_clock::now() < match_deadline)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    SerializedSample sample{encode_cdr(reply, id.cyclone)};
    eprosima::fastrtps::rtps::WriteParams params;
    if (!id.cyclone) params.related_sample_identity(id.identity);
    std::lock_guard<std::mutex> lock(write_mutex_);
    return replies_.publish(sample, params);
  }
  /// Requests that could not be read (malformed CDR), dropped unanswered.
  std::uint64_t malformed_requests() const { return malformed_.load(); }

 private:
  void on_request(const SerializedSample& sample, const eprosima::fastdds::dds::SampleInfo& info) {
    RequestId id;
    const auto& related = info.related_sample_identity;
    const bool fastrtps = related.writer_guid() != eprosima::fastrtps::rtps::GUID_t::unknown();
    CycloneRequestHeader header;
    if (!decode_cdr(sample.cdr, request_, fastrtps ? nullptr : &header)) {
      ++malformed_;
      return;
    }
    if (fastrtps) {
      id.identity = info.sample_identity;
      id.identity.writer_guid(related.writer_guid());
    } else {
      id.cyclone = header;
    }
    handler_(request_, id);
  }

  static constexpr std::chrono::milliseconds kReplyMatch{1000};
  Handler handler_;
  Request request_;  // listener thread only
  std::atomic<std::uint64_t> malformed_{0};
  std::mutex write_mutex_;
  Publisher<SerializedTypeOf<ReplyPST>> replies_;
  Subscription<SerializedTypeOf<RequestPST>> requests_;
};

template <class RequestPST, class ReplyPST>
class ServiceClient {
 public:
  using Request = typename RequestPST::type;
  using Reply = typename ReplyPST::type;

  ServiceClient(DdsParticipant& participant, const std::string& ros_service,
                ServiceFormat format = ServiceFormat::kFastrtps)
      : format_(format),
        requests_(participant, service_request_to_dds(ros_service), QosProfile::services()),
        replies_(participant, service_reply_to_dds(ros_service), QosProfile::services(),
                 [this](const SerializedSample& reply, const eprosima::fastdds::dds::SampleInfo& info) {
                   on_reply(reply, info);
                 }) {
    // rmw_cyclonedds takes the writer's 64-bit instance handle; the GUID's last 8 bytes are as unique.
    const auto guid = requests_.guid();
    std::memcpy(&client_id_, guid.guidPrefix.value + 8, 4);
    std::memcpy(reinterpret_cast<char*>(&client_id_) + 4, guid.entityId.value, 4);
  }

  /// True once a server's request reader and reply writer are both matched. The first time, it
  /// then waits kSettle more: matching is seen here before the server has matched us, and a
  /// volatile reader that matches the writer after a request was written drops that request.
  bool wait_for_service(std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!(requests_.matched() > 0 && replies_.matched() > 0)) {
      if (std::chrono::steady_clock::now() >= deadline) return false;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!settled_) {
      std::this_thread::sleep_for(kSettle);
      settled_ = true;
    }
    return true;
  }

  /// Sends `request` and waits for its reply; nullopt on timeout, or as soon as `give_up` (asked
  /// every 50 ms) says so. Not holding the lock while writing matters: Fast DDS delivers to a
  /// server in this process synchronously, inside write().
  std::optional<Reply> call(const Request& request, std::chrono::milliseconds timeout,
                            const std::function<bool()>& give_up = {}) {
    std::int64_t sequence = 0;
    {
      std::lock_guard<std::mutex> write_lock(write_mutex_);
      eprosima::fastrtps::rtps::WriteParams params;
      std::optional<CycloneRequestHeader> header;
      if (format_ == ServiceFormat::kCyclonedds) {
        header = CycloneRequestHeader{client_id_, ++next_sequence_};
      } else {
        params.related_sample_identity().writer_guid(replies_.guid());
      }
      SerializedSample sample{encode_cdr(request, header)};
      // A reply delivered inside publish() must find the sequence expected (cyclone: known now).
      if (header) sequence = header->sequence;
      if (!requests_.publish(sample, params)) return std::nullopt;
      if (!header) sequence = static_cast<std::int64_t>(params.sample_identity().sequence_number().to64long());
    }
    std::unique_lock<std::mutex> lock(mutex_);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    bool done = false;
    while (!done && std::chrono::steady_clock::now() < deadline) {
      done = cv_.wait_until(lock, std::min(deadline, std::chrono::steady_clock::now() + kGiveUpPoll),
                            [&] { return arrived_.count(sequence) > 0; });
      if (!done && give_up) {
        lock.unlock();  // give_up may take its time (waitid): replies keep arriving meanwhile
        const bool stop = give_up();
        lock.lock();
        if (stop) {
          done = arrived_.count(sequence) > 0;
          break;
        }
      }
    }
    if (!done) {
      abandoned_.insert(sequence);  // a late reply is dropped, not kept forever
      return std::nullopt;
    }
    std::optional<Reply> result = std::move(arrived_[sequence]);
    arrived_.erase(sequence);
    return result;
  }

 private:
  void on_reply(const SerializedSample& sample, const eprosima::fastdds::dds::SampleInfo& info) {
    Reply reply;
    std::int64_t sequence = 0;
    if (format_ == ServiceFormat::kCyclonedds) {
      CycloneRequestHeader header;
      if (info.related_sample_identity.writer_guid() != eprosima::fastrtps::rtps::GUID_t::unknown())
        return;  // an rmw_fastrtps-style reply, for someone else
      if (!decode_cdr(sample.cdr, reply, &header) || header.client_id != client_id_) return;
      sequence = header.sequence;
    } else {
      const auto& related = info.related_sample_identity;
      if (related.writer_guid() != replies_.guid() && related.writer_guid() != requests_.guid()) return;
      if (!decode_cdr(sample.cdr, reply, nullptr)) return;
      sequence = static_cast<std::int64_t>(related.sequence_number().to64long());
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (abandoned_.erase(sequence) > 0) return;
    arrived_[sequence] = std::move(reply);
    cv_.notify_all();
  }

  static constexpr std::chrono::milliseconds kSettle{100};
  static constexpr std::chrono::milliseconds kGiveUpPoll{50};
  ServiceFormat format_;
  std::uint64_t client_id_ = 0;
  std::int64_t next_sequence_ = 0;
  bool settled_ = false;
  std::mutex write_mutex_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<std::int64_t, Reply> arrived_;
  std::set<std::int64_t> abandoned_;
  Publisher<SerializedTypeOf<RequestPST>> requests_;
  Subscription<SerializedTypeOf<ReplyPST>> replies_;
};

}  // namespace snake_dc::runtime
