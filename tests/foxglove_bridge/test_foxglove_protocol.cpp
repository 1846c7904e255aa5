// The Foxglove WebSocket protocol's messages (foxglove/ws-protocol docs/spec.md, v1): the binary
// frames byte for byte, the JSON the server sends, and the client messages parsed or refused
// with what was wrong.
#include "snake_dc/foxglove_bridge/foxglove_protocol.hpp"

#include <gtest/gtest.h>

using namespace snake_dc::foxglove;
using nlohmann::json;

namespace {

std::string refusal(const std::string& text) {
  try {
    parse_client_text(text);
  } catch (const ProtocolError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(FoxgloveProtocol, BinaryFramesAreTheSpecsLittleEndianLayout) {
  const std::uint8_t payload[] = {0x00, 0x01, 0x00, 0x00, 0xab};
  EXPECT_EQ(message_data(0x04030201u, 0x0c0b0a0908070605ull, payload, sizeof payload),
            std::string("\x01\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c\x00\x01\x00\x00\xab", 18));
  EXPECT_EQ(time_message(0x0807060504030201ull), std::string("\x02\x01\x02\x03\x04\x05\x06\x07\x08", 9));
  const ClientData d = parse_client_binary(std::string("\x01\x07\x00\x00\x00\xde\xad", 7));
  EXPECT_EQ(d.channel, 7u);
  EXPECT_EQ(d.payload, (std::vector<std::uint8_t>{0xde, 0xad}));
  try {
    parse_client_binary(std::string("\x02\x00", 2));
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_STREQ(e.what(), "binary message: opcode 2, expected 1 (client message data)");
  }
  try {
    parse_client_binary(std::string("\x01\x00\x00", 3));
    FAIL();
  } catch (const ProtocolError& e) {
    EXPECT_STREQ(e.what(), "client message data: 3 bytes, expected at least 5");
  }
}

TEST(FoxgloveProtocol, ServerMessagesCarryTheSpecsFields) {
  EXPECT_EQ(json::parse(server_info("s", {"time"}, "42")),
            json::parse(R"({"op":"serverInfo","name":"s","capabilities":["time"],"supportedEncodings":["cdr"],)"
                        R"("metadata":{},"sessionId":"42"})"));
  EXPECT_EQ(json::parse(advertise({{3, "/tf", "tf2_msgs/msg/TFMessage", "x"}})),
            json::parse(R"({"op":"advertise","channels":[{"id":3,"topic":"/tf","encoding":"cdr",)"
                        R"("schemaName":"tf2_msgs/msg/TFMessage","schema":"x","schemaEncoding":"ros2msg"}]})"));
  EXPECT_EQ(json::parse(unadvertise({1, 2})), json::parse(R"({"op":"unadvertise","channelIds":[1,2]})"));
  EXPECT_EQ(json::parse(status(2, "no")), json::parse(R"({"op":"status","level":2,"message":"no"})"));
  EXPECT_EQ(json::parse(parameter_values(json::array(), "")),
            json::parse(R"({"op":"parameterValues","parameters":[]})"));
}

TEST(FoxgloveProtocol, ClientMessagesParseOrAreRefusedNamingTheField) {
  const auto s =
      std::get<Subscribe>(parse_client_text(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3}]})"));
  EXPECT_EQ(s.subscriptions, (std::vector<std::pair<std::uint32_t, std::uint32_t>>{{0, 3}}));
  const auto a = std::get<ClientAdvertise>(parse_client_text(
      R"({"op":"advertise","channels":[{"id":1,"topic":"/snake/cmd_vel","encoding":"cdr","schemaName":"geometry_msgs/msg/Twist"}]})"));
  ASSERT_EQ(a.channels.size(), 1u);
  EXPECT_EQ(a.channels[0].schema_name, "geometry_msgs/msg/Twist");
  const auto p = std::get<SetParameters>(parse_client_text(
      R"({"op":"setParameters","parameters":[{"name":"/n.x","value":1,"type":"float64"}],"id":"r"})"));
  EXPECT_EQ(p.parameters[0].type, "float64");
  EXPECT_EQ(p.id, "r");
  EXPECT_EQ(std::get<GetParameters>(parse_client_text(R"({"op":"getParameters","parameterNames":[]})")).names.size(),
            0u);

  EXPECT_EQ(refusal("[1]"), "not a JSON object");
  EXPECT_EQ(refusal("{"), "not a JSON object");
  EXPECT_EQ(refusal(R"({"op":"fly"})"), "unsupported op 'fly'");
  EXPECT_EQ(refusal(R"({"op":"subscribe"})"), "subscribe: no field 'subscriptions'");
  EXPECT_EQ(refusal(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":3}]})"),
            "subscribe: 'id' must be an unsigned 32-bit integer, got -1");
  EXPECT_EQ(refusal(R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":3}]})"),
            "subscribe: 'id' must be an unsigned 32-bit integer, got 4294967296");
  EXPECT_EQ(refusal(R"({"op":"advertise","channels":[{"id":1,"topic":5,"encoding":"cdr","schemaName":"x"}]})"),
            "advertise: 'topic' must be a string, got 5");
  EXPECT_EQ(refusal(R"({"op":"unsubscribe","subscriptionIds":"all"})"),
            "unsubscribe: 'subscriptionIds' must be an array, got \"all\"");
}
