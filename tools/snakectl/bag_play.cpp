#include "bag_play.hpp"

#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <thread>

#include "rosgraph_msgs/msg/ClockPubSubTypes.h"
#include "snake_dc/bag/mcap_reader.hpp"
#include "snake_dc/runtime/dds_participant.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/serialized_type.hpp"
#include "snake_dc/runtime/time_conversions.hpp"

namespace snake_dc::snakectl {

using namespace snake_dc::runtime;

namespace {
// rosbag2's offered_qos_profiles YAML: reliability 1 = reliable, durability 1 = transient local.
QosProfile qos_of(const std::map<std::string, std::string>& metadata) {
  auto it = metadata.find("offered_qos_profiles");
  const std::string y = it == metadata.end() ? "" : it->second;
  const bool reliable = y.find("reliability: 1") != std::string::npos;
  const bool transient_local = y.find("durability: 1") != std::string::npos;
  return {reliable, transient_local, transient_local ? 1 : 100};
}
}  // namespace

int play_bag(const std::string& path, const PlayOptions& options) {
  bag::McapContents bag;
  try {
    bag = bag::read_mcap(path);
  } catch (const std::exception& e) {
    std::cerr << "snakectl: " << e.what() << "\n";
    return 1;
  }
  const std::set<std::string> wanted(options.topics.begin(), options.topics.end());
  DdsParticipant participant("snakectl_bag_play",
                             ParticipantOptions{domain_id_from_environment(), false});  // UDP only, as snakectl
  std::map<std::uint16_t, std::unique_ptr<Publisher<SerializedType>>> publishers;
  for (const auto& [id, channel] : bag.channels) {
    if (!wanted.empty() && !wanted.count(channel.topic)) continue;
    if (options.clock && channel.topic == "/clock") continue;
    const std::string type = ros_type_to_dds(bag.schemas.at(channel.schema_id).name);
    auto* topic = participant.topic(topic_to_dds(channel.topic), [type] { return new SerializedType(type, 256); });
    publishers[id] = std::make_unique<Publisher<SerializedType>>(participant, topic, qos_of(channel.metadata));
    std::cout << "playing " << channel.topic << " [" << bag.schemas.at(channel.schema_id).name << "]\n";
  }
  std::unique_ptr<Publisher<rosgraph_msgs::msg::ClockPubSubType>> clock;
  if (options.clock)
    clock = std::make_unique<Publisher<rosgraph_msgs::msg::ClockPubSubType>>(participant, topic_to_dds("/clock"),
                                                                             QosProfile::sensor_data());
  std::cout.flush();
  std::this_thread::sleep_for(std::chrono::duration<double>(options.delay_s));
  const auto start = std::chrono::steady_clock::now();
  const std::uint64_t t0 = bag.messages.empty() ? 0 : bag.messages.front().log_time;
  std::uint64_t last_clock = 0;
  bool clock_sent = false;
  std::size_t played = 0;
  for (const auto& m : bag.messages) {
    auto it = publishers.find(m.channel_id);
    if (it == publishers.end()) continue;
    const double at = static_cast<double>(m.log_time - std::min(m.log_time, t0)) * 1e-9 / options.rate;
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(at)));
    if (clock && (!clock_sent || m.log_time != last_clock)) {
      rosgraph_msgs::msg::Clock c;
      c.clock(from_ns(static_cast<std::int64_t>(m.log_time)));
      clock->publish(c);
      last_clock = m.log_time;
      clock_sent = true;
    }
    it->second->publish(SerializedSample{m.data});
    ++played;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // reliable samples still in flight
  std::cout << "played " << played << " messages\n";
  return 0;
}

}  // namespace snake_dc::snakectl
