#include "snake_dc/foxglove_bridge/parameter_bridge.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "rcl_interfaces/msg/ParameterType.h"
#include "rcl_interfaces/srv/DescribeParametersPubSubTypes.h"
#include "rcl_interfaces/srv/GetParametersPubSubTypes.h"
#include "rcl_interfaces/srv/ListParametersPubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersPubSubTypes.h"
#include "snake_dc/runtime/service.hpp"

namespace snake_dc::foxglove {

namespace rm = rcl_interfaces::msg;
namespace rs = rcl_interfaces::srv;
namespace pt = rcl_interfaces::msg::ParameterType_Constants;
using nlohmann::json;
using runtime::ServiceClient;

json to_json(const rm::ParameterValue& v) {
  switch (v.type()) {
    case pt::PARAMETER_BOOL:
      return {{"value", v.bool_value()}};
    case pt::PARAMETER_INTEGER:
      return {{"value", v.integer_value()}};
    case pt::PARAMETER_DOUBLE:
      return {{"value", v.double_value()}, {"type", "float64"}};
    case pt::PARAMETER_STRING:
      return {{"value", v.string_value()}};
    case pt::PARAMETER_BOOL_ARRAY:
      return {{"value", v.bool_array_value()}};
    case pt::PARAMETER_INTEGER_ARRAY:
      return {{"value", v.integer_array_value()}};
    case pt::PARAMETER_DOUBLE_ARRAY:
      return {{"value", v.double_array_value()}, {"type", "float64_array"}};
    case pt::PARAMETER_STRING_ARRAY:
      return {{"value", v.string_array_value()}};
    default:
      return json::object();
  }
}

rm::ParameterValue from_json(const json& value, const std::string& type_hint) {
  rm::ParameterValue v;
  auto all = [&](auto pred) { return std::all_of(value.begin(), value.end(), pred); };
  if (type_hint == "float64" || (type_hint.empty() && value.is_number_float())) {
    if (!value.is_number()) throw std::invalid_argument("expected a number, got " + value.dump());
    v.type(pt::PARAMETER_DOUBLE);
    v.double_value(value.get<double>());
  } else if (type_hint == "float64_array") {
    if (!value.is_array() || !all([](const json& e) { return e.is_number(); }))
      throw std::invalid_argument("expected an array of numbers, got " + value.dump());
    v.type(pt::PARAMETER_DOUBLE_ARRAY);
    v.double_array_value(value.get<std::vector<double>>());
  } else if (!type_hint.empty()) {
    throw std::invalid_argument("type '" + type_hint + "': expected float64 or float64_array");
  } else if (value.is_boolean()) {
    v.type(pt::PARAMETER_BOOL);
    v.bool_value(value.get<bool>());
  } else if (value.is_number_integer()) {
    v.type(pt::PARAMETER_INTEGER);
    v.integer_value(value.get<std::int64_t>());
  } else if (value.is_string()) {
    v.type(pt::PARAMETER_STRING);
    v.string_value(value.get<std::string>());
  } else if (value.is_array() && !value.empty() && all([](const json& e) { return e.is_boolean(); })) {
    v.type(pt::PARAMETER_BOOL_ARRAY);
    v.bool_array_value(value.get<std::vector<bool>>());
  } else if (value.is_array() && !value.empty() && all([](const json& e) { return e.is_number_integer(); })) {
    v.type(pt::PARAMETER_INTEGER_ARRAY);
    v.integer_array_value(value.get<std::vector<std::int64_t>>());
  } else if (value.is_array() && !value.empty() && all([](const json& e) { return e.is_number(); })) {
    v.type(pt::PARAMETER_DOUBLE_ARRAY);
    v.double_array_value(value.get<std::vector<double>>());
  } else if (value.is_array() && !value.empty() && all([](const json& e) { return e.is_string(); })) {
    v.type(pt::PARAMETER_STRING_ARRAY);
    v.string_array_value(value.get<std::vector<std::string>>());
  } else {
    throw std::invalid_argument("no ROS parameter type holds " + value.dump());
  }
  return v;
}

struct ParameterBridge::Clients {
  Clients(runtime::DdsParticipant& p, const std::string& node)
      : list(p, node + "/list_parameters"), get(p, node + "/get_parameters"), set(p, node + "/set_parameters") {}
  ServiceClient<rs::ListParameters_RequestPubSubType, rs::ListParameters_ResponsePubSubType> list;
  ServiceClient<rs::GetParameters_RequestPubSubType, rs::GetParameters_ResponsePubSubType> get;
  ServiceClient<rs::SetParameters_RequestPubSubType, rs::SetParameters_ResponsePubSubType> set;
};

struct ParameterBridge::DescribeClients {
  DescribeClients(runtime::DdsParticipant& p, const std::string& node)
      : list(p, node + "/list_parameters"), describe(p, node + "/describe_parameters") {}
  ServiceClient<rs::ListParameters_RequestPubSubType, rs::ListParameters_ResponsePubSubType> list;
  ServiceClient<rs::DescribeParameters_RequestPubSubType, rs::DescribeParameters_ResponsePubSubType> describe;
};

ParameterBridge::ParameterBridge(runtime::DdsParticipant& participant, std::chrono::milliseconds timeout)
    : participant_(participant), timeout_(timeout) {}

ParameterBridge::~ParameterBridge() = default;

void ParameterBridge::add_node(const std::string& fqn) {
  std::lock_guard<std::mutex> lock(mutex_);
  nodes_.insert(fqn);
}

ParameterBridge::Clients* ParameterBridge::clients_of(const std::string& node) {
  auto& c = clients_[node];
  if (!c) c = std::make_unique<Clients>(participant_, node);
  return c.get();
}

namespace {
/// "/snake/controller.lateral.amplitude" -> ("/snake/controller", "lateral.amplitude").
std::pair<std::string, std::string> split(const std::string& name) {
  const auto slash = name.rfind('/');
  const auto dot = name.find('.', slash == std::string::npos ? 0 : slash);
  if (slash == std::string::npos || dot == std::string::npos) return {};
  return {name.substr(0, dot), name.substr(dot + 1)};
}
}  // namespace

json ParameterBridge::get(const std::vector<std::string>& names) {
  std::map<std::string, std::vector<std::string>> by_node;
  if (names.empty()) {
    std::set<std::string> nodes;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      nodes = nodes_;
    }
    for (const auto& node : nodes) {
      auto* c = clients_of(node);
      if (!c->list.wait_for_service(timeout_)) continue;
      if (auto r = c->list.call({}, timeout_)) by_node[node] = r->result().names();
    }
  } else {
    for (const auto& n : names)
      if (auto [node, parameter] = split(n); !node.empty()) by_node[node].push_back(parameter);
  }
  json out = json::array();
  for (const auto& [node, parameters] : by_node) {
    auto* c = clients_of(node);
    if (!c->get.wait_for_service(timeout_)) continue;
    rs::GetParameters_Request request;
    request.names(parameters);
    const auto reply = c->get.call(request, timeout_);
    if (!reply || reply->values().size() != parameters.size()) continue;
    for (std::size_t i = 0; i < parameters.size(); ++i) {
      json entry = to_json(reply->values()[i]);
      if (!entry.contains("value")) continue;  // not set
      entry["name"] = node + "." + parameters[i];
      out.push_back(entry);
    }
  }
  return out;
}

std::pair<json, std::string> ParameterBridge::set(const std::vector<ParameterSetting>& parameters) {
  std::string errors;
  auto refuse = [&](const std::string& why) { errors += (errors.empty() ? "" : "; ") + why; };
  std::vector<std::string> names;
  for (const auto& [name, value, type] : parameters) {
    const auto [node, parameter] = split(name);
    if (node.empty()) {
      refuse("'" + name + "': expected <node>.<parameter>, e.g. /snake/controller.strategy");
      continue;
    }
    rm::Parameter p;
    p.name(parameter);
    try {
      p.value(from_json(value, type));
    } catch (const std::invalid_argument& e) {
      refuse(name + ": " + e.what());
      continue;
    }
    auto* c = clients_of(node);
    if (!c->set.wait_for_service(timeout_)) {
      refuse(name + ": node " + node + " does not answer");
      continue;
    }
    rs::SetParameters_Request request;
    request.parameters({p});
    const auto reply = c->set.call(request, timeout_);
    if (!reply || reply->results().empty())
      refuse(name + ": no reply from " + node);
    else if (!reply->results()[0].successful())
      refuse(name + ": " + reply->results()[0].reason());
    names.push_back(name);
  }
  return {get(names), errors};
}

std::optional<json> ParameterBridge::describe(const std::string& node, std::chrono::milliseconds timeout) {
  auto& c = describe_clients_[node];
  if (!c) c = std::make_unique<DescribeClients>(participant_, node);
  if (!c->list.wait_for_service(timeout) || !c->describe.wait_for_service(timeout)) return std::nullopt;
  const auto names = c->list.call({}, timeout);
  if (!names) return std::nullopt;
  rs::DescribeParameters_Request request;
  request.names(names->result().names());
  const auto reply = c->describe.call(request, timeout);
  if (!reply) return std::nullopt;
  static const std::map<std::uint8_t, std::string> types = {{pt::PARAMETER_BOOL, "bool"},
                                                            {pt::PARAMETER_INTEGER, "int64"},
                                                            {pt::PARAMETER_DOUBLE, "float64"},
                                                            {pt::PARAMETER_STRING, "string"},
                                                            {pt::PARAMETER_DOUBLE_ARRAY, "float64_array"}};
  json out = json::array();
  for (const auto& d : reply->descriptors()) {
    json e = {{"name", d.name()}, {"description", d.description()}, {"read_only", d.read_only()}};
    if (const auto t = types.find(d.type()); t != types.end()) e["type"] = t->second;
    // "one of: a b c; ..." (runtime::to_msg's form, as ROS tools show additional_constraints).
    const std::string& constraints = d.additional_constraints();
    if (constraints.rfind("one of:", 0) == 0) {
      json choices = json::array();
      std::istringstream words(constraints.substr(7, constraints.find(';') - 7));
      for (std::string w; words >> w;) choices.push_back(w);
      e["choices"] = choices;
    }
    if (!d.floating_point_range().empty())
      e["range"] = {d.floating_point_range()[0].from_value(), d.floating_point_range()[0].to_value()};
    else if (!d.integer_range().empty())
      e["range"] = {d.integer_range()[0].from_value(), d.integer_range()[0].to_value()};
    out.push_back(e);
  }
  return out;
}

}  // namespace snake_dc::foxglove
