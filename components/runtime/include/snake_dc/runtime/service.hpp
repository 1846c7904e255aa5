#pragma once
/// ROS 2 services over DDS request/reply topics, correlated as rmw_fastrtps (Humble, Jazzy) does:
/// the client writes a request whose related_sample_identity carries its reply reader's GUID; the
/// server answers with related_sample_identity = {that GUID (or the request writer's), request
/// sequence number}; the client keeps replies that match its GUIDs and its sequence number.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <string>

#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/subscription.hpp"

namespace snake_dc::runtime {

/// Identity of one request, kept by a server to send its reply later.
using RequestId = eprosima::fastrtps::rtps::SampleIdentity;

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
                  [this](const Request& request, const eprosima::fastdds::dds::SampleInfo& info) {
                    RequestId id = info.sample_identity;
                    if (info.related_sample_identity.writer_guid() !=
                        eprosima::fastrtps::rtps::GUID_t::unknown())
                      id.writer_guid(info.related_sample_identity.writer_guid());
                    handler_(request, id);
                  }) {}

  /// Sends the reply to request `id`.
  bool reply(const RequestId& id, const Reply& reply) {
    eprosima::fastrtps::rtps::WriteParams params;
    params.related_sample_identity(id);
    std::lock_guard<std::mutex> lock(write_mutex_);
    return replies_.publish(reply, params);
  }

 private:
  Handler handler_;
  std::mutex write_mutex_;
  Publisher<ReplyPST> replies_;
  Subscription<RequestPST> requests_;
};

template <class RequestPST, class ReplyPST>
class ServiceClient {
 public:
  using Request = typename RequestPST::type;
  using Reply = typename ReplyPST::type;

  ServiceClient(DdsParticipant& participant, const std::string& ros_service)
      : requests_(participant, service_request_to_dds(ros_service), QosProfile::services()),
        replies_(participant, service_reply_to_dds(ros_service), QosProfile::services(),
                 [this](const Reply& reply, const eprosima::fastdds::dds::SampleInfo& info) {
                   on_reply(reply, info);
                 }) {}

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

  /// Sends `request` and waits for its reply; nullopt on timeout. Not holding the lock while
  /// writing matters: Fast DDS delivers to a server in this process synchronously, inside write().
  std::optional<Reply> call(const Request& request, std::chrono::milliseconds timeout) {
    eprosima::fastrtps::rtps::WriteParams params;
    params.related_sample_identity().writer_guid(replies_.guid());
    {
      std::lock_guard<std::mutex> write_lock(write_mutex_);
      if (!requests_.publish(request, params)) return std::nullopt;
    }
    const auto sequence = params.sample_identity().sequence_number();
    std::unique_lock<std::mutex> lock(mutex_);
    const bool done = cv_.wait_for(lock, timeout, [&] { return arrived_.count(sequence) > 0; });
    if (!done) {
      abandoned_.insert(sequence);  // a late reply is dropped, not kept forever
      return std::nullopt;
    }
    std::optional<Reply> result = std::move(arrived_[sequence]);
    arrived_.erase(sequence);
    return result;
  }

 private:
  void on_reply(const Reply& reply, const eprosima::fastdds::dds::SampleInfo& info) {
    const auto& related = info.related_sample_identity;
    if (related.writer_guid() != replies_.guid() && related.writer_guid() != requests_.guid()) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (abandoned_.erase(related.sequence_number()) > 0) return;
    arrived_[related.sequence_number()] = reply;
    cv_.notify_all();
  }

  static constexpr std::chrono::milliseconds kSettle{100};
  bool settled_ = false;
  std::mutex write_mutex_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::map<eprosima::fastrtps::rtps::SequenceNumber_t, Reply> arrived_;
  std::set<eprosima::fastrtps::rtps::SequenceNumber_t> abandoned_;
  Publisher<RequestPST> requests_;
  Subscription<ReplyPST> replies_;
};

}  // namespace snake_dc::runtime
