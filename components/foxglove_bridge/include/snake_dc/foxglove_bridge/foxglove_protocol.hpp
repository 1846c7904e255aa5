#pragma once
/// The Foxglove WebSocket protocol, subprotocol `foxglove.websocket.v1` (foxglove/ws-protocol
/// docs/spec.md), as messages: what the server sends (JSON text and binary frames) and what a
/// client may send, parsed and checked. No sockets, no DDS.
///
/// v1 is the name Foxglove's app, Lichtblick (the open-source fork) and npm's
/// @foxglove/ws-protocol client all offer; foxglove_bridge 3.x's newer name is not spoken here.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace snake_dc::foxglove {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

/// A message the protocol does not allow: what was wrong, for the client's status message.
struct ProtocolError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A server channel: one ROS topic, CDR messages, its ros2msg schema.
struct Channel {
  std::uint32_t id = 0;
  std::string topic, schema_name, schema;
};

// Server -> client.
std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::string& session_id);
std::string advertise(const std::vector<Channel>& channels);
std::string unadvertise(const std::vector<std::uint32_t>& channel_ids);
/// level 0 info, 1 warning, 2 error.
std::string status(int level, const std::string& message);
std::string parameter_values(const nlohmann::json& parameters, const std::string& id);
/// Binary Message Data (opcode 1): subscription id, receive time ns, the CDR message.
std::string message_data(std::uint32_t subscription, std::uint64_t receive_ns, const std::uint8_t* data,
                         std::size_t size);
/// Binary Time (opcode 2): the server's time (sim time), ns.
std::string time_message(std::uint64_t ns);

// Client -> server.
struct Subscribe {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions;  ///< (subscription id, channel id)
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
struct ClientChannel {
  std::uint32_t id = 0;
  std::string topic, encoding, schema_name;
};
struct ClientAdvertise {
  std::vector<ClientChannel> channels;
};
struct ClientUnadvertise {
  std::vector<std::uint32_t> channel_ids;
};
struct GetParameters {
  std::vector<std::string> names;
  std::string id;
};
/// One parameter of setParameters: its value and optional type hint ("float64", "float64_array").
struct ParameterSetting {
  std::string name;
  nlohmann::json value;
  std::string type;
};
struct SetParameters {
  std::vector<ParameterSetting> parameters;
  std::string id;
};
using ClientMessage =
    std::variant<Subscribe, Unsubscribe, ClientAdvertise, ClientUnadvertise, GetParameters, SetParameters>;

/// A client's JSON message; throws ProtocolError naming the field that is missing or wrong.
ClientMessage parse_client_text(const std::string& text);

/// A client's binary Client Message Data (opcode 1): channel id and the message.
struct ClientData {
  std::uint32_t channel = 0;
  std::vector<std::uint8_t> payload;
};
/// Throws ProtocolError for another opcode or a short frame.
ClientData parse_client_binary(const std::string& frame);

}  // namespace snake_dc::foxglove
