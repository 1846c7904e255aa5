#pragma once
/// The Foxglove bridge's session (private to the component): a WebSocket server whose clients
/// see every topic of the graph as a channel (raw CDR, ros2msg schemas) and may publish the
/// teleop inputs and get/set parameters; one worker thread handles client and discovery events
/// in order; samples are framed on the DDS listener thread and queued per client (a slow client
/// loses its oldest, never stalls the writer).

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "client_topics.hpp"
#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "snake_dc/foxglove_bridge/foxglove_bridge_component.hpp"
#include "snake_dc/foxglove_bridge/foxglove_bridge_settings.hpp"
#include "snake_dc/foxglove_bridge/foxglove_protocol.hpp"
#include "snake_dc/foxglove_bridge/parameter_bridge.hpp"
#include "snake_dc/foxglove_bridge/websocket_server.hpp"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/rate_loop.hpp"
#include "snake_dc/runtime/serialized_type.hpp"
#include "snake_dc/runtime/subscription.hpp"

namespace snake_dc::foxglove {

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

class FoxgloveBridgeComponent::Bridge : public fdds::DomainParticipantListener {
 public:
  using ClientId = WebSocketServer::ClientId;

  Bridge(FoxgloveBridgeComponent& node, FoxgloveBridgeSettings settings, std::string www);
  ~Bridge() override;
  void start_server();
  /// GET /api/parameters/<node fqn>: the node's parameter descriptors (JSON: the page's choices);
  /// GET /api/config/<file>: a config file as the nodes find it (a gait library the controller names).
  ApiReply api(const std::string& target);
  void stop_server();
  std::uint16_t port() const;
  void report(runtime::DiagnosticReport& r) const;

  // Discovery (Fast DDS threads): queue the work, never make endpoints here.
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override;
  void on_subscriber_discovery(fdds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override;

 private:
  struct ChannelState {
    Channel channel;
    std::string dds_topic, dds_type;
    bool reliable = false, latched = false;
    std::unique_ptr<runtime::Subscription<runtime::SerializedType>> subscription;
    std::map<ClientId, std::uint32_t> subscribers;  // client -> its subscription id (routes_mutex_)
  };
  struct ClientState {
    std::map<std::uint32_t, std::uint32_t> subscriptions;  // subscription id -> channel id
    std::map<std::uint32_t, ClientTopic*> published;       // client channel id -> topic
  };

  void post(std::function<void()> job);
  void work();
  void send(ClientId c, std::string frame, bool binary = false);

  // --- worker thread from here on ---

  void discovered(const std::string& dds_topic, const std::string& dds_type, bool reliable, bool latched);
  void opened(ClientId c);
  void closed(ClientId c);
  void refuse(ClientId c, const std::string& why);
  void on_text(ClientId c, const std::string& text);
  void handle(ClientId c, const Subscribe& m);
  void handle(ClientId c, const Unsubscribe& m);
  void handle(ClientId c, const ClientAdvertise& m);
  void handle(ClientId c, const ClientUnadvertise& m);
  void handle(ClientId c, const GetParameters& m);
  void handle(ClientId c, const SetParameters& m);
  void on_binary(ClientId c, const std::string& frame);
  void make_subscription(std::uint32_t channel_id);

  // A channel nobody watches any more loses its reader: the run pays nothing for it.
  void drop_subscription(std::uint32_t channel_id);

  /// `topic` held back by its writers to at most max_rate (as given when there is no limit).
  fdds::TopicDescription* at_most_max_rate(runtime::DdsParticipant& p, fdds::TopicDescription* topic) const;

  // Fast DDS listener thread: frame once per client and queue; never wait.
  void forward(std::uint32_t channel_id, const runtime::SerializedSample& sample);
  void send_time();

  FoxgloveBridgeComponent& node_;
  const FoxgloveBridgeSettings settings_;
  const std::string www_;
  const std::uint64_t min_interval_ns_;  // 1 / max_rate (0: no limit)
  std::unique_ptr<runtime::DdsParticipant> participant_;
  std::unique_ptr<ParameterBridge> parameters_;
  std::unique_ptr<runtime::Subscription<rosgraph_msgs::msg::ClockPubSubType>> clock_;
  std::atomic<std::int64_t> clock_ns_{0};
  std::unique_ptr<WebSocketServer> server_;  // under routes_mutex_ (made in start_server, taken in stop_server)
  std::unique_ptr<runtime::RateLoop> time_loop_;

  mutable std::mutex routes_mutex_;  // server_, channels_ (and their subscribers), by_topic_, open_clients_
  std::map<std::uint32_t, ChannelState> channels_;
  std::map<std::string, std::uint32_t> by_topic_;
  std::set<ClientId> open_clients_;
  std::uint32_t next_channel_ = 1;

  std::map<ClientId, ClientState> clients_;                            // worker only
  std::map<std::string, std::unique_ptr<ClientTopic>> client_topics_;  // worker only
  std::atomic<std::uint64_t> refused_{0}, forwarded_{0};

  std::mutex jobs_mutex_;
  std::condition_variable jobs_cv_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::thread worker_;
};
}  // namespace snake_dc::foxglove
