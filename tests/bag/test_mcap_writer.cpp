// The MCAP writer: its bytes where the specification fixes them, read back by this library's
// reader and by an independent one (npm's @mcap/core with Foxglove's ROS 2 decoder, read_mcap.mjs).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../helpers/mcap_reader.hpp"
#include "../helpers/test_support.hpp"
#include "sensor_msgs/msg/JointState.h"
#include "snake_dc/bag/mcap_reader.hpp"
#include "snake_dc/bag/mcap_writer.hpp"
#include "snake_dc/interfaces/message_definitions.hpp"
#include "snake_dc/runtime/service_wire.hpp"

using namespace snake_dc::bag;
using snake_dc::test::fresh;
using snake_dc::test::run_command;
using snake_dc::test::source;

namespace {

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

sensor_msgs::msg::JointState joint_state(int i) {
  sensor_msgs::msg::JointState m;
  m.header().stamp().sec(i / 100);
  m.header().stamp().nanosec(static_cast<std::uint32_t>((i % 100) * 10000000));
  m.name({"joint_01", "joint_02"});
  m.position({0.001 * i, -0.5 * i});
  m.effort({1.0, 2.0});
  return m;
}

// Writes `n` joint states on /js and one note on /note into a file with small chunks.
std::string write_sample_file(int n) {
  const std::string path = ::testing::TempDir() + fresh("sample") + ".mcap";
  McapWriter::Options options;
  options.chunk_size = 4096;  // several chunks
  McapWriter w(path, options);
  const auto js_schema = w.add_schema("sensor_msgs/msg/JointState", "ros2msg",
                                      *snake_dc::interfaces::ros2_message_definition("sensor_msgs/msg/JointState"));
  const auto js = w.add_channel(js_schema, "/js", "cdr", {{"offered_qos_profiles", ""}});
  for (int i = 0; i < n; ++i) {
    const auto t = static_cast<std::uint64_t>(i) * std::uint64_t{10000000};
    w.write(js, static_cast<std::uint32_t>(i), t, t, snake_dc::runtime::encode_cdr(joint_state(i), std::nullopt));
  }
  w.close();
  return path;
}

}  // namespace

TEST(McapWriter, StartsAndEndsWithTheMagicAndAHeaderOfProfileRos2) {
  const auto path = write_sample_file(3);
  const auto bytes = file_bytes(path);
  const std::vector<std::uint8_t> magic = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
  ASSERT_GT(bytes.size(), 32u);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + 8), magic);
  EXPECT_EQ(std::vector<std::uint8_t>(bytes.end() - 8, bytes.end()), magic);
  // Header: opcode 1, length = 4 + 4 ("ros2") + 4 + len(library).
  EXPECT_EQ(bytes[8], 0x01);
  const std::string library = "snake_dc mcap_writer";
  EXPECT_EQ(bytes[9], 8 + 4 + library.size());
  EXPECT_EQ(std::string(bytes.begin() + 21, bytes.begin() + 25), "ros2");
  // Footer: opcode 2, length 20, just before the trailing magic.
  EXPECT_EQ(bytes[bytes.size() - 8 - 29], 0x02);
  EXPECT_EQ(bytes[bytes.size() - 8 - 28], 20);
}

TEST(McapWriter, ReadsBackEveryMessageInOrderAcrossChunks) {
  const auto path = write_sample_file(500);
  const auto contents = read_mcap(path);
  EXPECT_EQ(contents.profile, "ros2");
  ASSERT_EQ(contents.channels.size(), 1u);
  EXPECT_EQ(contents.channels.begin()->second.topic, "/js");
  EXPECT_EQ(contents.schemas.begin()->second.name, "sensor_msgs/msg/JointState");
  ASSERT_EQ(contents.messages.size(), 500u);
  for (int i = 0; i < 500; ++i) {
    const auto& m = contents.messages[static_cast<std::size_t>(i)];
    EXPECT_EQ(m.sequence, static_cast<std::uint32_t>(i));
    EXPECT_EQ(m.log_time, static_cast<std::uint64_t>(i) * std::uint64_t{10000000});
    sensor_msgs::msg::JointState back;
    ASSERT_TRUE(snake_dc::runtime::decode_cdr(m.data, back, nullptr));
    EXPECT_EQ(back, joint_state(i));
  }
}

TEST(McapWriter, AnUnfinishedOrDamagedFileIsRefusedNamingIt) {
  const auto path = write_sample_file(50);
  auto bytes = file_bytes(path);
  const std::string cut = path + ".cut";
  std::ofstream(cut, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), 100);
  EXPECT_THROW(
      {
        try {
          read_mcap(cut);
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find(cut + ": not an MCAP file"), std::string::npos) << e.what();
          throw;
        }
      },
      std::runtime_error);
  // The first record after the Header (49 bytes with the magic) is a Chunk; its compressed
  // records start 9 + 44 bytes into it. Flip a byte there: zstd or the chunk CRC must catch it.
  ASSERT_EQ(bytes[49], 0x06);
  bytes[49 + 9 + 44 + 20] ^= 0xFF;
  const std::string damaged = path + ".damaged";
  std::ofstream(damaged, std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  EXPECT_THROW(read_mcap(damaged), std::runtime_error);
}

// The independent reader: @mcap/core finds the file through its footer, summary and chunk indexes,
// checks CRCs, and Foxglove's decoder reads every message with the ros2msg schema.
TEST(McapWriter, NpmMcapCoreAndRosmsg2DecodeEveryMessage) {
  const auto path = write_sample_file(300);
  const auto j = snake_dc::test::read_mcap(path, "/js");
  EXPECT_EQ(j["profile"], "ros2");
  EXPECT_GT(j["chunks"].get<int>(), 3);
  EXPECT_EQ(j["compression"], nlohmann::json::array({"zstd"}));
  EXPECT_EQ(j["message_count"], 300);
  EXPECT_EQ(j["topics"]["/js"]["schema"], "sensor_msgs/msg/JointState");
  EXPECT_EQ(j["topics"]["/js"]["message_encoding"], "cdr");
  ASSERT_EQ(j["dump"].size(), 300u);
  for (int i = 0; i < 300; ++i) {
    const auto& m = j["dump"][static_cast<std::size_t>(i)];
    EXPECT_EQ(m["log_time"].get<std::uint64_t>(), static_cast<std::uint64_t>(i) * std::uint64_t{10000000});
    EXPECT_EQ(m["message"]["position"][0].get<double>(), 0.001 * i);
    EXPECT_EQ(m["message"]["position"][1].get<double>(), -0.5 * i);
    EXPECT_EQ(m["message"]["name"][1], "joint_02");
    EXPECT_EQ(m["message"]["header"]["stamp"]["sec"].get<int>(), i / 100);
  }
}
