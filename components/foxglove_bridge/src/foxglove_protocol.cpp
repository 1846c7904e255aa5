#include "snake_dc/foxglove_bridge/foxglove_protocol.hpp"

#include <cstring>

namespace snake_dc::foxglove {
namespace {

using nlohmann::json;

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

const json& field(const json& j, const char* name, const std::string& op) {
  if (!j.contains(name)) throw ProtocolError(op + ": no field '" + name + "'");
  return j.at(name);
}
std::uint32_t id_of(const json& j, const char* name, const std::string& op) {
  const json& v = field(j, name, op);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() > 0xffffffffu)
    throw ProtocolError(op + ": '" + name + "' must be an unsigned 32-bit integer, got " + v.dump());
  return v.get<std::uint32_t>();
}
const json& array_of(const json& j, const char* name, const std::string& op) {
  const json& v = field(j, name, op);
  if (!v.is_array()) throw ProtocolError(op + ": '" + name + "' must be an array, got " + v.dump());
  return v;
}
std::string string_of(const json& j, const char* name, const std::string& op) {
  const json& v = field(j, name, op);
  if (!v.is_string()) throw ProtocolError(op + ": '" + name + "' must be a string, got " + v.dump());
  return v.get<std::string>();
}

}  // namespace

std::string server_info(const std::string& name, const std::vector<std::string>& capabilities,
                        const std::string& session_id) {
  return json{{"op", "serverInfo"},           {"name", name},
              {"capabilities", capabilities}, {"supportedEncodings", {"cdr"}},
              {"metadata", json::object()},   {"sessionId", session_id}}
      .dump();
}

std::string advertise(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const auto& c : channels)
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", "cdr"},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", "ros2msg"}});
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string unadvertise(const std::vector<std::uint32_t>& channel_ids) {
  return json{{"op", "unadvertise"}, {"channelIds", channel_ids}}.dump();
}

std::string status(int level, const std::string& message) {
  return json{{"op", "status"}, {"level", level}, {"message", message}}.dump();
}

std::string parameter_values(const json& parameters, const std::string& id) {
  json j{{"op", "parameterValues"}, {"parameters", parameters}};
  if (!id.empty()) j["id"] = id;
  return j.dump();
}

std::string message_data(std::uint32_t subscription, std::uint64_t receive_ns, const std::uint8_t* data,
                         std::size_t size) {
  std::string out;
  out.reserve(13 + size);
  out.push_back(1);
  put_u32(out, subscription);
  put_u64(out, receive_ns);
  out.append(reinterpret_cast<const char*>(data), size);
  return out;
}

std::string time_message(std::uint64_t ns) {
  std::string out(1, 2);
  put_u64(out, ns);
  return out;
}

ClientMessage parse_client_text(const std::string& text) {
  const json j = json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw ProtocolError("not a JSON object");
  const std::string op = string_of(j, "op", "message");
  if (op == "subscribe") {
    Subscribe s;
    for (const auto& e : array_of(j, "subscriptions", op))
      s.subscriptions.emplace_back(id_of(e, "id", op), id_of(e, "channelId", op));
    return s;
  }
  if (op == "unsubscribe") {
    Unsubscribe u;
    for (const auto& e : array_of(j, "subscriptionIds", op)) {
      if (!e.is_number_unsigned()) throw ProtocolError(op + ": 'subscriptionIds' must hold unsigned integers");
      u.subscription_ids.push_back(e.get<std::uint32_t>());
    }
    return u;
  }
  if (op == "advertise") {
    ClientAdvertise a;
    for (const auto& e : array_of(j, "channels", op))
      a.channels.push_back({id_of(e, "id", op), string_of(e, "topic", op), string_of(e, "encoding", op),
                            string_of(e, "schemaName", op)});
    return a;
  }
  if (op == "unadvertise") {
    ClientUnadvertise u;
    for (const auto& e : array_of(j, "channelIds", op)) {
      if (!e.is_number_unsigned()) throw ProtocolError(op + ": 'channelIds' must hold unsigned integers");
      u.channel_ids.push_back(e.get<std::uint32_t>());
    }
    return u;
  }
  if (op == "getParameters") {
    GetParameters g;
    for (const auto& e : array_of(j, "parameterNames", op)) {
      if (!e.is_string()) throw ProtocolError(op + ": 'parameterNames' must hold strings");
      g.names.push_back(e.get<std::string>());
    }
    if (j.contains("id")) g.id = string_of(j, "id", op);
    return g;
  }
  if (op == "setParameters") {
    SetParameters s;
    for (const auto& e : array_of(j, "parameters", op)) {
      ParameterSetting p{string_of(e, "name", op), e.value("value", json()), ""};
      if (e.contains("type")) p.type = string_of(e, "type", op);
      s.parameters.push_back(std::move(p));
    }
    if (j.contains("id")) s.id = string_of(j, "id", op);
    return s;
  }
  throw ProtocolError("unsupported op '" + op + "'");
}

ClientData parse_client_binary(const std::string& frame) {
  if (frame.empty() || frame[0] != 1)
    throw ProtocolError("binary message: opcode " +
                        (frame.empty() ? std::string("missing") : std::to_string(int(frame[0]))) +
                        ", expected 1 (client message data)");
  if (frame.size() < 5)
    throw ProtocolError("client message data: " + std::to_string(frame.size()) + " bytes, expected at least 5");
  ClientData d;
  for (std::size_t i = 0; i < 4; ++i)
    d.channel |= static_cast<std::uint32_t>(static_cast<unsigned char>(frame[1 + i])) << (8 * i);
  d.payload.assign(frame.begin() + 5, frame.end());
  return d;
}

}  // namespace snake_dc::foxglove
