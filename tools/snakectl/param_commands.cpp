#include "param_commands.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <iostream>
#include <sstream>

#include "rcl_interfaces/msg/ParameterType.h"
#include "rcl_interfaces/srv/DescribeParametersPubSubTypes.h"
#include "rcl_interfaces/srv/GetParametersPubSubTypes.h"
#include "rcl_interfaces/srv/ListParametersPubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersPubSubTypes.h"
#include "snake_dc/runtime/parameter_services.hpp"
#include "snake_dc/runtime/parameters.hpp"

namespace snake_dc::snakectl {

namespace rm = rcl_interfaces::msg;
namespace rs = rcl_interfaces::srv;
namespace pt = rcl_interfaces::msg::ParameterType_Constants;
using runtime::ServiceClient;

namespace {

template <class RequestPST, class ReplyPST>
std::optional<typename ReplyPST::type> call(const ServiceTarget& target, const std::string& service,
                                            const typename RequestPST::type& request) {
  ServiceClient<RequestPST, ReplyPST> client(target.participant, service, target.format);
  if (!client.wait_for_service(target.timeout)) return std::nullopt;
  return client.call(request, target.timeout);
}

int not_found(const std::string& node, const std::string& service) {
  std::cerr << "Node not found: " << node << " (" << service << " did not answer)\n";
  return 1;
}

std::optional<rs::GetParameters_Response> get(const ServiceTarget& target, const std::string& node,
                                              const std::vector<std::string>& names) {
  rs::GetParameters_Request request;
  request.names(names);
  return call<rs::GetParameters_RequestPubSubType, rs::GetParameters_ResponsePubSubType>(
      target, node + "/get_parameters", request);
}

std::optional<rs::ListParameters_Response> list(const ServiceTarget& target, const std::string& node) {
  return call<rs::ListParameters_RequestPubSubType, rs::ListParameters_ResponsePubSubType>(
      target, node + "/list_parameters", rs::ListParameters_Request{});
}

// Python's repr of a float, as ros2 prints it: shortest round trip, ".0" on whole numbers.
std::string number(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v).ptr;
  std::string s(text, end);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

rm::ParameterValue parse_parameter_value(const std::string& text) {
  rm::ParameterValue v;
  YAML::Node node;
  try {
    node = YAML::Load(text);
  } catch (const YAML::Exception&) {
    v.type(pt::PARAMETER_STRING);
    v.string_value(text);
    return v;
  }
  auto scalar = [](const YAML::Node& n, rm::ParameterValue& out) {
    const std::string s = n.Scalar();
    if (n.Tag() != "!") {
      if (s == "true" || s == "True" || s == "false" || s == "False") {
        out.type(pt::PARAMETER_BOOL);
        out.bool_value(s == "true" || s == "True");
        return;
      }
      try {
        std::size_t used = 0;
        const long long i = std::stoll(s, &used);
        if (used == s.size()) {
          out.type(pt::PARAMETER_INTEGER);
          out.integer_value(i);
          return;
        }
        const double d = std::stod(s, &used);
        if (used == s.size()) {
          out.type(pt::PARAMETER_DOUBLE);
          out.double_value(d);
          return;
        }
      } catch (const std::exception&) {
      }
    }
    out.type(pt::PARAMETER_STRING);
    out.string_value(s);
  };
  if (node.IsSequence()) {
    std::vector<rm::ParameterValue> items;
    std::vector<std::string> texts;
    for (const auto& item : node) {
      rm::ParameterValue x;
      if (item.IsScalar()) scalar(item, x);
      items.push_back(x);
      texts.push_back(item.IsScalar() ? item.Scalar() : "");
    }
    bool numbers = !items.empty();
    for (const auto& x : items)
      numbers = numbers && (x.type() == pt::PARAMETER_DOUBLE || x.type() == pt::PARAMETER_INTEGER);
    if (numbers) {
      v.type(pt::PARAMETER_DOUBLE_ARRAY);
      for (const auto& x : items)
        v.double_array_value().push_back(x.type() == pt::PARAMETER_DOUBLE ? x.double_value()
                                                                          : static_cast<double>(x.integer_value()));
      return v;
    }
    v.type(pt::PARAMETER_STRING_ARRAY);
    v.string_array_value(texts);
    return v;
  }
  if (node.IsScalar()) {
    scalar(node, v);
    return v;
  }
  v.type(pt::PARAMETER_STRING);
  v.string_value(text);
  return v;
}

std::string describe_value(const rm::ParameterValue& v) {
  std::ostringstream out;
  switch (v.type()) {
    case pt::PARAMETER_BOOL:
      out << "Boolean value is: " << (v.bool_value() ? "True" : "False");
      break;
    case pt::PARAMETER_INTEGER:
      out << "Integer value is: " << v.integer_value();
      break;
    case pt::PARAMETER_DOUBLE:
      out << "Double value is: " << number(v.double_value());
      break;
    case pt::PARAMETER_STRING:
      out << "String value is: " << v.string_value();
      break;
    case pt::PARAMETER_DOUBLE_ARRAY: {
      out << "Double values are: array('d', [";
      for (std::size_t i = 0; i < v.double_array_value().size(); ++i)
        out << (i ? ", " : "") << number(v.double_array_value()[i]);
      out << "])";
      break;
    }
    case pt::PARAMETER_STRING_ARRAY: {
      out << "String values are: [";
      for (std::size_t i = 0; i < v.string_array_value().size(); ++i)
        out << (i ? ", " : "") << "'" << v.string_array_value()[i] << "'";
      out << "]";
      break;
    }
    default:
      out << "Parameter not set.";
      break;
  }
  return out.str();
}

int param_list(const ServiceTarget& target, const std::string& node) {
  auto reply = list(target, node);
  if (!reply) return not_found(node, "list_parameters");
  std::vector<std::string> names = reply->result().names();
  std::sort(names.begin(), names.end());
  for (const auto& n : names) std::cout << "  " << n << "\n";
  return 0;
}

int param_get(const ServiceTarget& target, const std::string& node, const std::string& name) {
  auto reply = get(target, node, {name});
  if (!reply || reply->values().size() != 1) return not_found(node, "get_parameters");
  std::cout << describe_value(reply->values()[0]) << "\n";
  return reply->values()[0].type() == pt::PARAMETER_NOT_SET ? 1 : 0;
}

int param_set(const ServiceTarget& target, const std::string& node, const std::string& name, const std::string& value) {
  rs::SetParameters_Request request;
  rm::Parameter p;
  p.name(name);
  p.value(parse_parameter_value(value));
  request.parameters().push_back(p);
  auto reply = call<rs::SetParameters_RequestPubSubType, rs::SetParameters_ResponsePubSubType>(
      target, node + "/set_parameters", request);
  if (!reply || reply->results().size() != 1) return not_found(node, "set_parameters");
  const auto& r = reply->results()[0];
  if (r.successful()) {
    std::cout << "Set parameter successful\n";
    return 0;
  }
  std::cout << "Setting parameter failed: " << r.reason() << "\n";
  return 1;
}

int param_dump(const ServiceTarget& target, const std::string& node) {
  auto names = list(target, node);
  if (!names) return not_found(node, "list_parameters");
  auto values = get(target, node, names->result().names());
  if (!values || values->values().size() != names->result().names().size()) return not_found(node, "get_parameters");
  runtime::Parameters parameters;
  for (std::size_t i = 0; i < values->values().size(); ++i)
    if (auto v = runtime::from_msg(values->values()[i])) parameters.set(names->result().names()[i], *v);
  std::cout << parameters.to_yaml(node);
  return 0;
}

int param_describe(const ServiceTarget& target, const std::string& node, const std::string& name) {
  rs::DescribeParameters_Request request;
  request.names({name});
  auto reply = call<rs::DescribeParameters_RequestPubSubType, rs::DescribeParameters_ResponsePubSubType>(
      target, node + "/describe_parameters", request);
  if (!reply) return not_found(node, "describe_parameters");
  if (reply->descriptors().size() != 1) {
    std::cout << "Parameter not set: " << name << "\n";
    return 1;
  }
  static const char* kTypes[] = {"not set",    "boolean",       "integer",       "double",       "string",
                                 "byte array", "boolean array", "integer array", "double array", "string array"};
  const auto& d = reply->descriptors()[0];
  std::cout << "Parameter name: " << d.name() << "\n  Type: " << (d.type() < 10 ? kTypes[d.type()] : "unknown")
            << "\n  Description: " << d.description() << "\n  Constraints:\n";
  if (d.read_only()) std::cout << "    Read only: true\n";
  for (const auto& r : d.floating_point_range())
    std::cout << "    Min value: " << number(r.from_value()) << "\n    Max value: " << number(r.to_value()) << "\n";
  for (const auto& r : d.integer_range())
    std::cout << "    Min value: " << r.from_value() << "\n    Max value: " << r.to_value() << "\n";
  if (!d.additional_constraints().empty()) std::cout << "    " << d.additional_constraints() << "\n";
  return 0;
}

}  // namespace snake_dc::snakectl
