// snakectl bag play, recorded: a bag played with --clock and recorded again by the run recorder
// gives the same samples, byte for byte and in order, at the recorded times (/clock).
#include <gtest/gtest.h>

#include <cstdlib>

#include "../helpers/test_support.hpp"
#include "sensor_msgs/msg/JointState.h"
#include "snake_dc/bag/mcap_reader.hpp"
#include "snake_dc/bag/mcap_writer.hpp"
#include "snake_dc/interfaces/message_definitions.hpp"
#include "snake_dc/launch/bag_recorder.hpp"
#include "snake_dc/runtime/service_wire.hpp"
#include "std_msgs/msg/String.h"

using namespace snake_dc;
using snake_dc::test::built;
using snake_dc::test::fresh;
using snake_dc::test::run_command;

TEST(BagPlay, ReplayRecordedAgainGivesTheSameSamplesAtTheRecordedTimes) {
  // In a domain of its own (helpers/test_domain.cpp): other tests' simulators publish /clock too.
  const std::string ns = "/" + fresh("play");
  const std::string original = ::testing::TempDir() + fresh("original") + ".mcap";
  const std::string replay = ::testing::TempDir() + fresh("replay") + ".mcap";
  const std::string reliable = "- history: 1\n  depth: 100\n  reliability: 1\n  durability: 2\n";
  {
    bag::McapWriter w(original);
    const auto js_schema = w.add_schema("sensor_msgs/msg/JointState", "ros2msg",
                                        *interfaces::ros2_message_definition("sensor_msgs/msg/JointState"));
    const auto note_schema =
        w.add_schema("std_msgs/msg/String", "ros2msg", *interfaces::ros2_message_definition("std_msgs/msg/String"));
    const auto js = w.add_channel(js_schema, ns + "/joint_states", "cdr", {{"offered_qos_profiles", reliable}});
    const auto note = w.add_channel(note_schema, ns + "/note", "cdr", {{"offered_qos_profiles", reliable}});
    for (int i = 0; i < 100; ++i) {
      const std::uint64_t t = std::uint64_t{1000000000} + static_cast<std::uint64_t>(i) * std::uint64_t{10000000};
      sensor_msgs::msg::JointState m;
      m.position({0.01 * i, -0.02 * i});
      w.write(js, static_cast<std::uint32_t>(i), t, t, runtime::encode_cdr(m, std::nullopt));
      if (i % 20 == 0) {
        std_msgs::msg::String s;
        s.data("note " + std::to_string(i));
        w.write(note, static_cast<std::uint32_t>(i / 20), t, t, runtime::encode_cdr(s, std::nullopt));
      }
    }
  }
  std::map<std::string, std::uint64_t> counts;
  {
    launch::BagRecorder recorder(replay, {ns + "/joint_states", ns + "/note", "/clock"});
    std::string out;
    ASSERT_EQ(run_command({built("snakectl"), "bag", "play", original, "--rate", "4", "--clock", "--delay", "2"}, out,
                          std::chrono::milliseconds(30000)),
              0)
        << out;
    EXPECT_NE(out.find("playing " + ns + "/joint_states [sensor_msgs/msg/JointState]"), std::string::npos) << out;
    EXPECT_NE(out.find("played 105 messages"), std::string::npos) << out;
    recorder.finish();
    counts = recorder.counts();
  }
  const auto a = bag::read_mcap(original), b = bag::read_mcap(replay);
  auto by_topic = [](const bag::McapContents& c) {
    std::map<std::string, std::vector<const bag::McapMessage*>> out;
    for (const auto& m : c.messages) out[c.channels.at(m.channel_id).topic].push_back(&m);
    return out;
  };
  auto original_topics = by_topic(a), replayed = by_topic(b);
  for (const std::string& topic : {ns + "/joint_states", ns + "/note"}) {
    ASSERT_EQ(replayed[topic].size(), original_topics[topic].size()) << topic;
    for (std::size_t i = 0; i < original_topics[topic].size(); ++i) {
      // As sent: RTPS carries a payload in whole 4-byte words, so a receiver sees it padded with
      // zeros to a multiple of 4 (Fast DDS 2.9 leaves the encapsulation's padding count at 0).
      auto sent = original_topics[topic][i]->data;
      sent.resize((sent.size() + 3) / 4 * 4, 0);
      EXPECT_EQ(replayed[topic][i]->data, sent) << topic << " #" << i;
      // Stamped by the recorder with the latest /clock: the message's own time, or the one before
      // when the message overtook its clock tick (two writers, no order between them).
      const auto want = original_topics[topic][i]->log_time, got = replayed[topic][i]->log_time;
      EXPECT_TRUE(got == want || got + 10000000ull == want) << topic << " #" << i << ": " << got << " vs " << want;
    }
  }
  // /clock: one tick per recorded time, 1.00 s to 1.99 s.
  ASSERT_GE(replayed["/clock"].size(), 95u);
  EXPECT_LE(replayed["/clock"].size(), 100u);
  EXPECT_EQ(replayed["/clock"].back()->log_time, 1990000000ull);
  EXPECT_EQ(counts[ns + "/joint_states"], 100u);
}
