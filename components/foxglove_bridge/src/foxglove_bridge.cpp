#include "foxglove_bridge.hpp"

#include <chrono>
#include <fstream>
#include <iterator>

#include "snake_dc/interfaces/message_definitions.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/service_wire.hpp"
#include "snake_dc/runtime/thread_handover.hpp"
#include "snake_dc/runtime/time_conversions.hpp"

namespace snake_dc::foxglove {

using namespace snake_dc::runtime;
using ClientId = WebSocketServer::ClientId;

namespace {

std::uint64_t wall_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch())
          .count());
}

}  // namespace

FoxgloveBridgeComponent::Bridge::Bridge(FoxgloveBridgeComponent& node, FoxgloveBridgeSettings settings, std::string www)
    : node_(node),
      settings_(std::move(settings)),
      www_(std::move(www)),
      min_interval_ns_(settings_.max_rate > 0 ? static_cast<std::uint64_t>(1e9 / settings_.max_rate) : 0) {
  worker_ = std::thread([this] { work(); });
  // Before the participant whose listener is this: its discovery callbacks (Fast DDS threads)
  // start inside the participant's creation and hand every get_parameters reader to parameters_
  // (made after it, a node discovered meanwhile crashed the bridge in configure: issue 46).
  parameters_ = std::make_unique<ParameterBridge>(node_.participant());
  handed_over(this);  // to the discovery callbacks, which may run on another participant's thread
  // Two participants: this one (with the discovery listener) holds only the channels' readers,
  // every topic on it registered as raw CDR; the node's holds what is typed (the clock, the
  // parameter clients, the client publishers). One topic cannot be both on one participant:
  // a raw reader on a topic first made typed is handed samples decoded as the typed message.
  participant_ =
      std::make_unique<DdsParticipant>(node_.fqn(), ParticipantOptions{domain_id_from_environment(), true, this});
  // The clock too at most max_rate: it stamps what goes out at that rate (and the time messages).
  fdds::TopicDescription* clock = at_most_max_rate(
      node_.participant(), node_.participant().topic<rosgraph_msgs::msg::ClockPubSubType>(topic_to_dds("/clock")));
  clock_ = std::make_unique<Subscription<rosgraph_msgs::msg::ClockPubSubType>>(
      node_.participant(), clock, QosProfile::sensor_data(),
      [this](const rosgraph_msgs::msg::Clock& c, const auto&) { clock_ns_ = to_ns(c.clock()); });
}

FoxgloveBridgeComponent::Bridge::~Bridge() {
  stop_server();
  {
    std::lock_guard<std::mutex> lock(jobs_mutex_);
    stopping_ = true;
  }
  jobs_cv_.notify_all();
  worker_.join();
  clock_.reset();
  {  // endpoints before the participant; the listener (this) outlives it
    std::vector<std::unique_ptr<Subscription<SerializedType>>> gone;
    {
      std::lock_guard<std::mutex> lock(routes_mutex_);
      for (auto& [id, c] : channels_) gone.push_back(std::move(c.subscription));
    }
    // Deleted here, outside routes_mutex_, which their callback (forward) takes.
  }
  client_topics_.clear();
  participant_.reset();
  taken_over(this);     // after its last discovery callback (Fast DDS ends them with the participant)
  parameters_.reset();  // after the participant: its discovery callbacks use it until then
}

void FoxgloveBridgeComponent::Bridge::start_server() {
  WebSocketServer::Options o;
  o.address = settings_.address;
  o.port = static_cast<std::uint16_t>(settings_.port);
  o.subprotocol = kSubprotocol;
  o.http_root = www_;
  o.queue_limit = static_cast<std::size_t>(settings_.client_queue);
  o.api = [this](const std::string& target) { return api(target); };
  WebSocketServer::Handlers h;
  h.on_open = [this](ClientId c) { post([this, c] { opened(c); }); };
  h.on_close = [this](ClientId c) { post([this, c] { closed(c); }); };
  h.on_text = [this](ClientId c, const std::string& text) { post([this, c, text] { on_text(c, text); }); };
  h.on_binary = [this](ClientId c, const std::string& data) { post([this, c, data] { on_binary(c, data); }); };
  std::uint16_t port = 0;
  {
    // The worker waits while the server is made: a client that connects at once has its opened()
    // run only once server_ is set, else its serverInfo was sent to no server and dropped (a client
    // then waited for ever: seen under ThreadSanitizer, issue 46).
    std::lock_guard<std::mutex> jobs(jobs_mutex_);
    auto server = std::make_unique<WebSocketServer>(o, std::move(h));
    port = server->port();
    std::lock_guard<std::mutex> lock(routes_mutex_);  // send(), forward() and send_time() read it under this
    server_ = std::move(server);
  }
  time_loop_ = std::make_unique<RateLoop>(1.0 / settings_.time_rate, [this](double) { send_time(); });
  node_.log_info("Foxglove WebSocket (" + std::string(kSubprotocol) + ") and the page on http://" + settings_.address +
                 ":" + std::to_string(port) + "/");
}

ApiReply FoxgloveBridgeComponent::Bridge::api(const std::string& target) {
  const std::string path = target.substr(0, target.find('?'));
  auto starts = [&](const char* prefix) { return path.rfind(prefix, 0) == 0; };
  if (path.find("..") != std::string::npos) return {};
  if (starts("/api/parameters/")) {
    const std::string node = path.substr(std::string("/api/parameters").size());
    // On the server's thread: a short timeout (an answering node replies in milliseconds).
    const auto described = parameters_->describe(node, std::chrono::milliseconds(1000));
    if (!described) return {503, "text/plain", "node " + node + " does not answer describe_parameters\n"};
    return {200, "application/json", described->dump()};
  }
  if (starts("/api/config/") && path.size() > 5 && path.compare(path.size() - 5, 5, ".yaml") == 0) {
    const std::string found = runtime::find_shipped_config_file(path.substr(std::string("/api/config/").size()));
    std::ifstream in(found);
    if (found.empty() || !in) return {};
    return {200, "text/plain", std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>())};
  }
  return {};
}

void FoxgloveBridgeComponent::Bridge::stop_server() {
  time_loop_.reset();
  std::unique_ptr<WebSocketServer> server;
  {
    // Taken under the lock its readers hold (a Fast DDS thread forwarding a sample, the worker
    // sending), destroyed outside it: its thread's handlers post jobs, which take no route lock.
    std::lock_guard<std::mutex> lock(routes_mutex_);
    server = std::move(server_);
  }
  server.reset();  // joins its thread: no handler runs after this
  // The clients' state goes on the worker, after the jobs the server queued before it ended (an
  // opened() still queued would otherwise add its client back; clients_ is the worker's).
  post([this] {
    std::lock_guard<std::mutex> lock(routes_mutex_);
    open_clients_.clear();
    for (auto& [id, c] : channels_) c.subscribers.clear();
    clients_.clear();
  });
}

std::uint16_t FoxgloveBridgeComponent::Bridge::port() const {
  std::lock_guard<std::mutex> lock(routes_mutex_);
  return server_ ? server_->port() : 0;
}

void FoxgloveBridgeComponent::Bridge::report(DiagnosticReport& r) const {
  std::lock_guard<std::mutex> lock(routes_mutex_);
  r.add("clients", static_cast<std::uint64_t>(open_clients_.size()));
  r.add("channels", static_cast<std::uint64_t>(channels_.size()));
  r.add("dropped_frames", server_ ? server_->dropped() : 0);
  r.add("refused_client_messages", refused_.load());
  r.add("forwarded_messages", forwarded_.load());
  if (server_) r.add("url", "http://" + settings_.address + ":" + std::to_string(server_->port()) + "/");
}

// Discovery (Fast DDS threads): queue the work, never make endpoints here.
void FoxgloveBridgeComponent::Bridge::on_publisher_discovery(fdds::DomainParticipant*,
                                                             rtps::WriterDiscoveryInfo&& info) {
  if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
  const std::string topic = info.info.topicName().to_string(), type = info.info.typeName().to_string();
  const bool reliable = info.info.m_qos.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS;
  const bool latched = info.info.m_qos.m_durability.kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  post([this, topic, type, reliable, latched] { discovered(topic, type, reliable, latched); });
}

void FoxgloveBridgeComponent::Bridge::on_subscriber_discovery(fdds::DomainParticipant*,
                                                              rtps::ReaderDiscoveryInfo&& info) {
  taken_over(this);
  // What it read (parameters_), to ~Bridge, which releases parameters_ after the participant.
  struct HandBack {
    const void* bridge;
    ~HandBack() { handed_over(bridge); }
  } hand_back{this};
  if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
  const std::string service = dds_request_to_service(info.info.topicName().to_string());
  const std::string suffix = "/get_parameters";
  if (service.size() > suffix.size() && service.compare(service.size() - suffix.size(), suffix.size(), suffix) == 0)
    parameters_->add_node(service.substr(0, service.size() - suffix.size()));
}

void FoxgloveBridgeComponent::Bridge::post(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> lock(jobs_mutex_);
    jobs_.push_back(std::move(job));
  }
  jobs_cv_.notify_one();
}

void FoxgloveBridgeComponent::Bridge::work() {
  std::unique_lock<std::mutex> lock(jobs_mutex_);
  for (;;) {
    jobs_cv_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
    if (stopping_) return;
    auto job = std::move(jobs_.front());
    jobs_.pop_front();
    lock.unlock();
    job();
    lock.lock();
  }
}

void FoxgloveBridgeComponent::Bridge::send(ClientId c, std::string frame, bool binary) {
  std::lock_guard<std::mutex> lock(routes_mutex_);  // stop_server() takes server_ under it
  if (server_) server_->send(c, std::move(frame), binary);
}

void FoxgloveBridgeComponent::Bridge::discovered(const std::string& dds_topic, const std::string& dds_type,
                                                 bool reliable, bool latched) {
  const std::string ros_topic = dds_to_topic(dds_topic);
  if (ros_topic.empty() || by_topic_.count(dds_topic)) return;  // services, discovery info; a second writer
  const std::string ros_type = dds_type_to_ros(dds_type);
  const std::string* definition = interfaces::ros2_message_definition(ros_type);
  if (!definition) return;
  ChannelState state;
  state.channel = {next_channel_++, ros_topic, ros_type, *definition};
  state.dds_topic = dds_topic;
  state.dds_type = dds_type;
  state.reliable = reliable;
  state.latched = latched;
  const Channel channel = state.channel;
  std::vector<ClientId> clients;
  {
    std::lock_guard<std::mutex> lock(routes_mutex_);
    by_topic_[dds_topic] = channel.id;
    channels_.emplace(channel.id, std::move(state));
    clients.assign(open_clients_.begin(), open_clients_.end());
  }
  for (ClientId c : clients) send(c, foxglove::advertise({channel}));
}

void FoxgloveBridgeComponent::Bridge::opened(ClientId c) {
  std::vector<std::string> capabilities = {"time", "parameters"};
  if (settings_.client_publish) capabilities.push_back("clientPublish");
  send(c, foxglove::server_info("snake_dc foxglove_bridge " + node_.fqn(), capabilities, std::to_string(wall_ns())));
  std::vector<Channel> all;
  {
    std::lock_guard<std::mutex> lock(routes_mutex_);
    open_clients_.insert(c);
    for (const auto& [id, s] : channels_) all.push_back(s.channel);
  }
  clients_[c];
  send(c, foxglove::advertise(all));
}

void FoxgloveBridgeComponent::Bridge::closed(ClientId c) {
  std::vector<std::uint32_t> emptied;
  {
    std::lock_guard<std::mutex> lock(routes_mutex_);
    open_clients_.erase(c);
    for (auto& [id, s] : channels_)
      if (s.subscribers.erase(c) && s.subscribers.empty()) emptied.push_back(id);
  }
  clients_.erase(c);
  for (auto id : emptied) drop_subscription(id);
}

void FoxgloveBridgeComponent::Bridge::refuse(ClientId c, const std::string& why) {
  ++refused_;
  send(c, foxglove::status(2, why));
}

void FoxgloveBridgeComponent::Bridge::on_text(ClientId c, const std::string& text) {
  ClientMessage message;
  try {
    message = parse_client_text(text);
  } catch (const ProtocolError& e) {
    return refuse(c, e.what());
  }
  std::visit([&](const auto& m) { handle(c, m); }, message);
}

void FoxgloveBridgeComponent::Bridge::handle(ClientId c, const Subscribe& m) {
  auto& client = clients_[c];
  for (const auto& [sub_id, channel_id] : m.subscriptions) {
    if (client.subscriptions.count(sub_id)) {
      refuse(c, "subscribe: subscription id " + std::to_string(sub_id) + " is in use");
      continue;
    }
    bool known, needs_reader;
    {
      std::lock_guard<std::mutex> lock(routes_mutex_);
      auto it = channels_.find(channel_id);
      known = it != channels_.end();
      if (known) {
        needs_reader = !it->second.subscription;
        it->second.subscribers[c] = sub_id;
      }
    }
    if (!known) {
      refuse(c, "subscribe: no channel " + std::to_string(channel_id));
      continue;
    }
    client.subscriptions[sub_id] = channel_id;
    if (needs_reader) make_subscription(channel_id);
  }
}

void FoxgloveBridgeComponent::Bridge::handle(ClientId c, const Unsubscribe& m) {
  auto& client = clients_[c];
  for (auto sub_id : m.subscription_ids) {
    auto it = client.subscriptions.find(sub_id);
    if (it == client.subscriptions.end()) continue;
    const std::uint32_t channel_id = it->second;
    client.subscriptions.erase(it);
    bool emptied = false;
    {
      std::lock_guard<std::mutex> lock(routes_mutex_);
      auto& s = channels_.at(channel_id);
      s.subscribers.erase(c);
      emptied = s.subscribers.empty();
    }
    if (emptied) drop_subscription(channel_id);
  }
}

void FoxgloveBridgeComponent::Bridge::handle(ClientId c, const ClientAdvertise& m) {
  if (!settings_.client_publish) return refuse(c, "advertise: client publishing is off (client_publish)");
  for (const auto& ch : m.channels) {
    std::string relative = ch.topic;
    const std::string ns_prefix = node_.ns() + "/";
    if (relative.rfind(ns_prefix, 0) == 0) relative = relative.substr(ns_prefix.size());
    const auto kind = client_topic_kinds().find(relative);
    if (kind == client_topic_kinds().end()) {
      refuse(c, "advertise: clients may publish " + ns_prefix + "{cmd_vel, gait, joy}, not '" + ch.topic + "'");
      continue;
    }
    if (ch.encoding != "cdr" || ch.schema_name != kind->second.type) {
      refuse(c, "advertise " + ch.topic + ": expected encoding cdr and schemaName " + kind->second.type + ", got " +
                    ch.encoding + " and " + ch.schema_name);
      continue;
    }
    auto& topic = client_topics_[relative];
    if (!topic) topic = kind->second.make(node_.participant(), node_.resolve(relative));
    clients_[c].published[ch.id] = topic.get();
  }
}

void FoxgloveBridgeComponent::Bridge::handle(ClientId c, const ClientUnadvertise& m) {
  for (auto id : m.channel_ids) clients_[c].published.erase(id);
}

void FoxgloveBridgeComponent::Bridge::handle(ClientId c, const GetParameters& m) {
  send(c, foxglove::parameter_values(parameters_->get(m.names), m.id));
}

void FoxgloveBridgeComponent::Bridge::handle(ClientId c, const SetParameters& m) {
  auto [values, error] = parameters_->set(m.parameters);
  if (!error.empty()) refuse(c, "setParameters: " + error);
  if (!m.id.empty()) send(c, foxglove::parameter_values(values, m.id));
}

void FoxgloveBridgeComponent::Bridge::on_binary(ClientId c, const std::string& frame) {
  ClientData data;
  try {
    data = parse_client_binary(frame);
  } catch (const ProtocolError& e) {
    return refuse(c, e.what());
  }
  auto& published = clients_[c].published;
  auto it = published.find(data.channel);
  if (it == published.end())
    return refuse(c, "message on channel " + std::to_string(data.channel) + ": not advertised");
  if (!it->second->publish(data.payload))
    refuse(c,
           "message on channel " + std::to_string(data.channel) + ": its CDR does not decode as the advertised type");
}

void FoxgloveBridgeComponent::Bridge::make_subscription(std::uint32_t channel_id) {
  std::string dds_topic, dds_type;
  QosProfile qos;
  {
    std::lock_guard<std::mutex> lock(routes_mutex_);
    const auto& s = channels_.at(channel_id);
    dds_topic = s.dds_topic;
    dds_type = s.dds_type;
    qos = {s.reliable, s.latched, s.latched ? 1 : 10};
  }
  fdds::TopicDescription* topic =
      participant_->topic(dds_topic, [dds_type] { return new SerializedType(dds_type, 256); });
  // At most max_rate per channel, held back by the writer: a dropped sample costs the loop no
  // send (latched channels, sent once, always go).
  if (!qos.transient_local) topic = at_most_max_rate(*participant_, topic);
  auto subscription = std::make_unique<Subscription<SerializedType>>(
      *participant_, topic, qos,
      [this, channel_id](const SerializedSample& sample, const fdds::SampleInfo&) { forward(channel_id, sample); });
  std::lock_guard<std::mutex> lock(routes_mutex_);
  auto& s = channels_.at(channel_id);
  if (s.subscribers.empty()) return;  // everyone left meanwhile: `subscription` goes now
  s.subscription = std::move(subscription);
}

// A channel nobody watches any more loses its reader: the run pays nothing for it.
void FoxgloveBridgeComponent::Bridge::drop_subscription(std::uint32_t channel_id) {
  std::unique_ptr<Subscription<SerializedType>> gone;
  {
    std::lock_guard<std::mutex> lock(routes_mutex_);
    auto& s = channels_.at(channel_id);
    if (!s.subscribers.empty()) return;
    gone = std::move(s.subscription);
  }
  // `gone` is deleted here, outside routes_mutex_, which its callback (forward) takes.
}

/// `topic` held back by its writers to at most max_rate (as given when there is no limit).
fdds::TopicDescription* FoxgloveBridgeComponent::Bridge::at_most_max_rate(DdsParticipant& p,
                                                                          fdds::TopicDescription* topic) const {
  if (min_interval_ns_ == 0) return topic;
  return p.min_period_topic(static_cast<fdds::Topic*>(topic), static_cast<std::int64_t>(min_interval_ns_));
}

// Fast DDS listener thread: frame once per client and queue; never wait.
void FoxgloveBridgeComponent::Bridge::forward(std::uint32_t channel_id, const SerializedSample& sample) {
  const std::uint64_t t = clock_ns_ > 0 ? static_cast<std::uint64_t>(clock_ns_.load()) : wall_ns();
  std::lock_guard<std::mutex> lock(routes_mutex_);
  const auto it = channels_.find(channel_id);
  if (it == channels_.end() || !server_) return;
  for (const auto& [client, sub_id] : it->second.subscribers) {
    server_->send(client, foxglove::message_data(sub_id, t, sample.cdr.data(), sample.cdr.size()), true, true);
    ++forwarded_;
  }
}

void FoxgloveBridgeComponent::Bridge::send_time() {
  const std::int64_t t = clock_ns_.load();
  if (t <= 0) return;
  std::lock_guard<std::mutex> lock(routes_mutex_);
  for (ClientId c : open_clients_) server_->send(c, foxglove::time_message(static_cast<std::uint64_t>(t)), true, true);
}

}  // namespace snake_dc::foxglove
