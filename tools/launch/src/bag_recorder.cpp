#include "snake_dc/launch/bag_recorder.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include <algorithm>
#include <chrono>
#include <sstream>

#include "rosgraph_msgs/msg/Clock.h"
#include "snake_dc/bag/mcap_writer.hpp"
#include "snake_dc/interfaces/message_definitions.hpp"
#include "snake_dc/launch/launch_spec.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/serialized_type.hpp"
#include "snake_dc/runtime/service_wire.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/thread_handover.hpp"
#include "snake_dc/runtime/time_conversions.hpp"

namespace snake_dc::launch {

using namespace snake_dc::runtime;
namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

class BagRecorder::Discovery : public fdds::DomainParticipantListener {
 public:
  explicit Discovery(BagRecorder& r) : recorder_(r) {}
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    taken_over(&recorder_);
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    {
      std::lock_guard<std::mutex> lock(recorder_.mutex_);
      recorder_.pending_.emplace_back(info.info.topicName().to_string(), info.info.typeName().to_string(),
                                      info.info.m_qos.m_reliability.kind == fdds::RELIABLE_RELIABILITY_QOS,
                                      info.info.m_qos.m_durability.kind == fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
    }
    recorder_.cv_.notify_all();
    handed_over(&recorder_);  // to the destructor, which ends the participant (and so these calls) first
  }

 private:
  BagRecorder& recorder_;
};

struct BagRecorder::Channel {
  std::string topic, type;
  std::uint16_t id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t count = 0;
  std::unique_ptr<Subscription<SerializedType>> subscription;
};

namespace {
// rosbag2's offered_qos_profiles for one writer (reliability 1 reliable / 2 best effort,
// durability 1 transient local / 2 volatile, history 1 keep last).
std::string offered_qos(bool reliable, bool transient_local) {
  std::ostringstream y;
  y << "- history: 1\n  depth: " << (transient_local ? 1 : 10) << "\n  reliability: " << (reliable ? 1 : 2)
    << "\n  durability: " << (transient_local ? 1 : 2)
    << "\n  deadline:\n    sec: 2147483647\n    nsec: 4294967295\n  lifespan:\n    sec: 2147483647\n"
       "    nsec: 4294967295\n  liveliness: 1\n  liveliness_lease_duration:\n    sec: 2147483647\n"
       "    nsec: 4294967295\n  avoid_ros_namespace_conventions: false";
  return y.str();
}
}  // namespace

BagRecorder::BagRecorder(const std::string& path, std::vector<std::string> topics, const std::string& participant_name)
    : discovery_(std::make_unique<Discovery>(*this)),
      wanted_(topics.begin(), topics.end()),
      writer_(std::make_unique<bag::McapWriter>(path)) {
  handed_over(this);  // to the participant's discovery thread, by the participant made below
  participant_ = std::make_unique<DdsParticipant>(
      participant_name, ParticipantOptions{domain_id_from_environment(), true, discovery_.get()});
  thread_ = std::thread([this] { run(); });
}

BagRecorder::~BagRecorder() {
  finish();
  // The participant first: its discovery listener locks mutex_ and notifies cv_, which are
  // declared after it and so would otherwise go before it (ThreadSanitizer saw the race).
  participant_.reset();
  taken_over(this);
}

void BagRecorder::run() {
  // An observer: this thread (zstd, file writes) yields the cores to the loop's processes, as the
  // bridge's process does (its launch node's nice); Linux nices threads one by one.
  setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), kObserverNice);
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [&] { return stopping_ || !pending_.empty() || !samples_.empty(); });
    if (!samples_.empty()) {  // written outside the lock: a listener never waits for zstd
      std::deque<Sample> batch;
      batch.swap(samples_);
      lock.unlock();
      for (auto& s : batch) writer_->write(s.channel->id, s.channel->sequence++, s.time, s.time, s.cdr);
      lock.lock();
      for (auto& s : batch) ++s.channel->count;
      continue;  // more may have come meanwhile; stopping writes them first
    }
    if (stopping_) return;
    if (pending_.empty()) continue;
    auto [topic, type, reliable, transient_local] = pending_.front();
    pending_.pop_front();
    lock.unlock();
    subscribe(topic, type, reliable, transient_local);
    lock.lock();
  }
}

void BagRecorder::subscribe(const std::string& dds_topic, const std::string& dds_type, bool reliable,
                            bool transient_local) {
  const std::string ros_topic = dds_to_topic(dds_topic);
  if (ros_topic.empty()) return;  // services, ros_discovery_info: not a ROS topic
  if (!wanted_.empty() && !wanted_.count(ros_topic)) return;
  const std::string ros_type = dds_type_to_ros(dds_type);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    auto it = channels_.find(dds_topic);
    if (it != channels_.end()) return;  // a second writer: the subscription hears it already
    const std::string* definition = interfaces::ros2_message_definition(ros_type);
    if (definition == nullptr) {
      unrecorded_[ros_topic] = "no message definition for " + ros_type;
      return;
    }
    auto channel = std::make_unique<Channel>();
    channel->topic = ros_topic;
    channel->type = ros_type;
    const auto schema = writer_->add_schema(ros_type, "ros2msg", *definition);
    channel->id = writer_->add_channel(schema, ros_topic, "cdr",
                                       {{"offered_qos_profiles", offered_qos(reliable, transient_local)}});
    channels_[dds_topic] = std::move(channel);
  }
  Channel* channel = channels_.at(dds_topic).get();  // stays: channels are never erased before finish()
  QosProfile qos{reliable, transient_local, transient_local ? 1 : 1000};
  auto* topic = participant_->topic(dds_topic, [dds_type] { return new SerializedType(dds_type, 256); });
  const bool is_clock = ros_topic == "/clock";
  std::unique_ptr<Subscription<SerializedType>> subscription;
  try {
    subscription = std::make_unique<Subscription<SerializedType>>(
        *participant_, topic, qos, [this, channel, is_clock](const SerializedSample& s, const fdds::SampleInfo&) {
          if (rosgraph_msgs::msg::Clock c; is_clock && decode_cdr(s.cdr, c, nullptr))
            clock_ns_.store(to_ns(c.clock()));  // the recording's time, its own sample included
          const auto t = static_cast<std::uint64_t>(std::max<std::int64_t>(0, clock_ns_.load()));
          {
            std::lock_guard<std::mutex> lock(mutex_);
            if (stopping_) return;
            samples_.push_back({channel, t, s.cdr});  // the writer thread compresses, not this one
          }
          cv_.notify_all();
        });
  } catch (const std::exception& e) {  // DDS Security: the launch's permissions do not cover the topic
    std::lock_guard<std::mutex> lock(mutex_);
    unrecorded_[ros_topic] = std::string("no reader allowed: ") + e.what();  // its channel stays empty
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  channel->subscription = std::move(subscription);
}

bool BagRecorder::wait_for(const std::vector<std::string>& topics, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    std::vector<Subscription<SerializedType>*> subscriptions;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (const auto& t : topics) {
        auto it = channels_.find(topic_to_dds(t));
        subscriptions.push_back(it != channels_.end() ? it->second->subscription.get() : nullptr);
      }
    }
    // matched() takes the reader's lock, under which Fast DDS delivers samples to the callback,
    // which takes mutex_: asked under mutex_ it deadlocked (seen in a fresh-root run, in one process).
    // The subscriptions live until finish(), which nobody calls meanwhile.
    if (std::all_of(subscriptions.begin(), subscriptions.end(), [](auto* s) { return s && s->matched() > 0; }))
      return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

void BagRecorder::finish() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return;
    stopping_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();     // it writes what was queued first
  for (auto& [topic, channel] : channels_) {  // outside the lock: a callback may be waiting for it
    channel->subscription.reset();
  }
  std::lock_guard<std::mutex> lock(mutex_);
  writer_->close();
}

std::map<std::string, std::uint64_t> BagRecorder::counts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, std::uint64_t> out;
  for (const auto& [dds, c] : channels_) out[c->topic] = c->count;
  return out;
}

std::map<std::string, std::string> BagRecorder::types() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, std::string> out;
  for (const auto& [dds, c] : channels_) out[c->topic] = c->type;
  return out;
}

std::map<std::string, std::string> BagRecorder::unrecorded() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return unrecorded_;
}

}  // namespace snake_dc::launch
