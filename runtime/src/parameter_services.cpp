#include "snake_dc/runtime/parameter_services.hpp"

#include <algorithm>
#include <cfloat>
#include <limits>

#include "rcl_interfaces/msg/ParameterEventPubSubTypes.h"
#include "rcl_interfaces/msg/ParameterType.h"
#include "rcl_interfaces/srv/DescribeParametersPubSubTypes.h"
#include "rcl_interfaces/srv/GetParameterTypesPubSubTypes.h"
#include "rcl_interfaces/srv/GetParametersPubSubTypes.h"
#include "rcl_interfaces/srv/ListParametersPubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersAtomicallyPubSubTypes.h"
#include "rcl_interfaces/srv/SetParametersPubSubTypes.h"
#include "snake_dc/runtime/lifecycle_node.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/service.hpp"
#include "snake_dc/runtime/time_conversions.hpp"

namespace snake_dc::runtime {

namespace rm = rcl_interfaces::msg;
namespace rs = rcl_interfaces::srv;
namespace pt = rcl_interfaces::msg::ParameterType_Constants;

std::uint8_t to_ros_parameter_type(ParameterType type) {
  switch (type) {
    case ParameterType::kBool:
      return pt::PARAMETER_BOOL;
    case ParameterType::kInteger:
      return pt::PARAMETER_INTEGER;
    case ParameterType::kDouble:
      return pt::PARAMETER_DOUBLE;
    case ParameterType::kString:
      return pt::PARAMETER_STRING;
    case ParameterType::kDoubleArray:
      return pt::PARAMETER_DOUBLE_ARRAY;
    case ParameterType::kStringArray:
      return pt::PARAMETER_STRING_ARRAY;
  }
  return pt::PARAMETER_NOT_SET;
}

rm::ParameterValue to_msg(const ParameterValue& value) {
  rm::ParameterValue m;
  std::visit(
      [&](const auto& v) {
        using V = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<V, bool>) {
          m.type(pt::PARAMETER_BOOL);
          m.bool_value(v);
        } else if constexpr (std::is_same_v<V, std::int64_t>) {
          m.type(pt::PARAMETER_INTEGER);
          m.integer_value(v);
        } else if constexpr (std::is_same_v<V, double>) {
          m.type(pt::PARAMETER_DOUBLE);
          m.double_value(v);
        } else if constexpr (std::is_same_v<V, std::string>) {
          m.type(pt::PARAMETER_STRING);
          m.string_value(v);
        } else if constexpr (std::is_same_v<V, std::vector<double>>) {
          m.type(pt::PARAMETER_DOUBLE_ARRAY);
          m.double_array_value(v);
        } else {
          m.type(pt::PARAMETER_STRING_ARRAY);
          m.string_array_value(v);
        }
      },
      value);
  return m;
}

std::optional<ParameterValue> from_msg(const rm::ParameterValue& m) {
  switch (m.type()) {
    case pt::PARAMETER_BOOL:
      return m.bool_value();
    case pt::PARAMETER_INTEGER:
      return m.integer_value();
    case pt::PARAMETER_DOUBLE:
      return m.double_value();
    case pt::PARAMETER_STRING:
      return m.string_value();
    case pt::PARAMETER_DOUBLE_ARRAY:
      return m.double_array_value();
    case pt::PARAMETER_STRING_ARRAY:
      return m.string_array_value();
    default:
      return std::nullopt;  // not set, byte/bool/integer arrays: no parameter here has them
  }
}

namespace {

// rclcpp's type names, for its refusal text.
std::string ros_type_name(std::uint8_t type) {
  switch (type) {
    case pt::PARAMETER_NOT_SET:
      return "not set";
    case pt::PARAMETER_BOOL:
      return "bool";
    case pt::PARAMETER_INTEGER:
      return "integer";
    case pt::PARAMETER_DOUBLE:
      return "double";
    case pt::PARAMETER_STRING:
      return "string";
    case pt::PARAMETER_BYTE_ARRAY:
      return "byte_array";
    case pt::PARAMETER_BOOL_ARRAY:
      return "bool_array";
    case pt::PARAMETER_INTEGER_ARRAY:
      return "integer_array";
    case pt::PARAMETER_DOUBLE_ARRAY:
      return "double_array";
    case pt::PARAMETER_STRING_ARRAY:
      return "string_array";
    default:
      return "unknown type " + std::to_string(type);
  }
}

}  // namespace

bool is_read_only(const ParameterDescriptor& d, State state) {
  return !d.live && (state == State::kInactive || state == State::kActive);
}

rm::ParameterDescriptor to_msg(const ParameterDescriptor& d, bool read_only) {
  rm::ParameterDescriptor m;
  m.name(d.name);
  m.type(to_ros_parameter_type(d.type));
  m.description(d.description);
  std::string constraints;
  if (!d.choices.empty()) {
    constraints = "one of:";
    for (const auto& c : d.choices) constraints += " " + c;
    constraints += "; ";
  }
  if (d.type == ParameterType::kDoubleArray && (d.min || d.max)) constraints += "every element in range; ";
  constraints += d.live ? "changes live" : "read at configure: set it while unconfigured";
  m.additional_constraints(constraints);
  m.read_only(read_only);
  m.dynamic_typing(false);
  if (d.min || d.max) {
    if (d.type == ParameterType::kDouble || d.type == ParameterType::kDoubleArray) {
      rm::FloatingPointRange r;
      r.from_value(d.min.value_or(-DBL_MAX));
      r.to_value(d.max.value_or(DBL_MAX));
      r.step(0.0);
      m.floating_point_range().push_back(r);
    } else if (d.type == ParameterType::kInteger) {
      rm::IntegerRange r;
      r.from_value(d.min ? static_cast<std::int64_t>(*d.min) : std::numeric_limits<std::int64_t>::min());
      r.to_value(d.max ? static_cast<std::int64_t>(*d.max) : std::numeric_limits<std::int64_t>::max());
      r.step(0);
      m.integer_range().push_back(r);
    }
  }
  return m;
}

rm::ListParametersResult list_parameters(const ParameterDeclarations& declarations,
                                         const std::vector<std::string>& prefixes, std::uint64_t depth) {
  // rclcpp NodeParameters::list_parameters, with '.' as the separator.
  constexpr std::uint64_t kRecursive = rcl_interfaces::srv::ListParameters_Request_Constants::DEPTH_RECURSIVE;
  auto dots = [](const std::string& s) { return static_cast<std::uint64_t>(std::count(s.begin(), s.end(), '.')); };
  rm::ListParametersResult result;
  for (const auto& [name, d] : declarations.all()) {
    bool listed = prefixes.empty() && (depth == kRecursive || dots(name) < depth);
    for (const auto& prefix : prefixes) {
      if (listed) break;
      if (name == prefix) {
        listed = true;
      } else if (name.rfind(prefix + ".", 0) == 0) {
        listed = depth == kRecursive || dots(name.substr(prefix.size() + 1)) < depth;
      }
    }
    if (!listed) continue;
    result.names().push_back(name);
    const auto last = name.rfind('.');
    if (last == std::string::npos) continue;
    const std::string prefix = name.substr(0, last);
    if (std::find(result.prefixes().begin(), result.prefixes().end(), prefix) == result.prefixes().end())
      result.prefixes().push_back(prefix);
  }
  return result;
}

std::optional<ParameterValue> accept_parameter_change(const ParameterDeclarations& declarations,
                                                      const rm::Parameter& change, State state, std::string& why) {
  const ParameterDescriptor* d = declarations.find(change.name());
  if (d == nullptr) {
    why = "parameter '" + change.name() + "' is not declared";
    return std::nullopt;
  }
  if (state != State::kUnconfigured && state != State::kInactive && state != State::kActive) {
    why = "parameter '" + change.name() + "' cannot be set: the node is " + label(state);
    return std::nullopt;
  }
  if (change.value().type() == pt::PARAMETER_NOT_SET) {
    why = "parameter '" + change.name() + "' cannot be undeclared (it is statically typed)";
    return std::nullopt;
  }
  auto value = from_msg(change.value());
  const std::uint8_t declared = to_ros_parameter_type(d->type);
  const bool integer_for_double = declared == pt::PARAMETER_DOUBLE && change.value().type() == pt::PARAMETER_INTEGER;
  if (!value || (change.value().type() != declared && !integer_for_double)) {
    why = "Wrong parameter type, parameter {" + change.name() + "} is of type {" + ros_type_name(declared) +
          "}, setting it to {" + ros_type_name(change.value().type()) + "} is not allowed.";
    return std::nullopt;
  }
  if (integer_for_double) value = static_cast<double>(std::get<std::int64_t>(*value));
  if (auto error = value_error(*d, *value); !error.empty()) {
    why = "parameter '" + change.name() + "': " + error;
    return std::nullopt;
  }
  if (is_read_only(*d, state)) {
    why = "parameter '" + change.name() + "' is read-only while the node is " + label(state) +
          ": it is read at configure (set it while unconfigured)";
    return std::nullopt;
  }
  return value;
}

struct ParameterServices::Endpoints {
  explicit Endpoints(LifecycleNode& owner)
      : node(owner),
        events(owner.participant(), topic_to_dds("/parameter_events"), QosProfile{true, false, 1000}),
        list(owner.participant(), owner.fqn() + "/list_parameters",
             [this](const rs::ListParameters_Request& request, const RequestId& id) {
               rs::ListParameters_Response reply;
               reply.result(list_parameters(this->node.declarations(), request.prefixes(), request.depth()));
               list.reply(id, reply);
             }),
        describe(owner.participant(), owner.fqn() + "/describe_parameters",
                 [this](const rs::DescribeParameters_Request& request, const RequestId& id) {
                   rs::DescribeParameters_Response reply;
                   const State now = this->node.state();
                   for (const auto& name : request.names()) {
                     const auto* d = this->node.declarations().find(name);
                     if (d == nullptr) {  // rclcpp answers nothing at all for an unknown name
                       reply.descriptors().clear();
                       break;
                     }
                     reply.descriptors().push_back(to_msg(*d, is_read_only(*d, now)));
                   }
                   describe.reply(id, reply);
                 }),
        get(owner.participant(), owner.fqn() + "/get_parameters",
            [this](const rs::GetParameters_Request& request, const RequestId& id) {
              rs::GetParameters_Response reply;
              const auto values = this->node.parameter_values();
              for (const auto& name : request.names()) {
                auto it = values.find(name);
                reply.values().push_back(it == values.end() ? rm::ParameterValue{} : to_msg(it->second));
              }
              get.reply(id, reply);
            }),
        get_types(owner.participant(), owner.fqn() + "/get_parameter_types",
                  [this](const rs::GetParameterTypes_Request& request, const RequestId& id) {
                    rs::GetParameterTypes_Response reply;
                    for (const auto& name : request.names()) {
                      const auto* d = this->node.declarations().find(name);
                      reply.types().push_back(d ? to_ros_parameter_type(d->type) : pt::PARAMETER_NOT_SET);
                    }
                    get_types.reply(id, reply);
                  }),
        set(owner.participant(), owner.fqn() + "/set_parameters",
            [this](const rs::SetParameters_Request& request, const RequestId& id) {
              this->node.post([this, request, id] {
                rs::SetParameters_Response reply;
                std::vector<rm::Parameter> changed;
                for (const auto& p : request.parameters()) {  // each on its own, as rclcpp does
                  const auto r = this->node.set_parameters({p});
                  rm::SetParametersResult m;
                  m.successful(r.successful);
                  m.reason(r.reason);
                  reply.results().push_back(m);
                  if (r.successful) changed.push_back(p);
                }
                publish_changed(changed);
                set.reply(id, reply);
              });
            }),
        set_atomically(owner.participant(), owner.fqn() + "/set_parameters_atomically",
                       [this](const rs::SetParametersAtomically_Request& request, const RequestId& id) {
                         this->node.post([this, request, id] {
                           const auto r = this->node.set_parameters(request.parameters());
                           rs::SetParametersAtomically_Response reply;
                           reply.result().successful(r.successful);
                           reply.result().reason(r.reason);
                           if (r.successful) publish_changed(request.parameters());
                           set_atomically.reply(id, reply);
                         });
                       }) {
    rm::ParameterEvent event = make_event();
    for (const auto& [name, value] : node.parameter_values()) {
      rm::Parameter p;
      p.name(name);
      p.value(to_msg(value));
      event.new_parameters().push_back(p);
    }
    events.publish(event);
  }

  rm::ParameterEvent make_event() const {
    rm::ParameterEvent event;
    event.stamp(from_ns(node.now_ns()));
    event.node(node.fqn());
    return event;
  }

  void publish_changed(const std::vector<rm::Parameter>& changed) {
    if (changed.empty()) return;
    rm::ParameterEvent event = make_event();
    const auto values = node.parameter_values();  // as stored: an integer given for a double is a double
    for (auto p : changed) {
      p.value(to_msg(values.at(p.name())));
      event.changed_parameters().push_back(p);
    }
    events.publish(event);
  }

  LifecycleNode& node;
  Publisher<rm::ParameterEventPubSubType> events;
  ServiceServer<rs::ListParameters_RequestPubSubType, rs::ListParameters_ResponsePubSubType> list;
  ServiceServer<rs::DescribeParameters_RequestPubSubType, rs::DescribeParameters_ResponsePubSubType> describe;
  ServiceServer<rs::GetParameters_RequestPubSubType, rs::GetParameters_ResponsePubSubType> get;
  ServiceServer<rs::GetParameterTypes_RequestPubSubType, rs::GetParameterTypes_ResponsePubSubType> get_types;
  ServiceServer<rs::SetParameters_RequestPubSubType, rs::SetParameters_ResponsePubSubType> set;
  ServiceServer<rs::SetParametersAtomically_RequestPubSubType, rs::SetParametersAtomically_ResponsePubSubType>
      set_atomically;
};

ParameterServices::ParameterServices(LifecycleNode& node) : endpoints_(std::make_unique<Endpoints>(node)) {}
ParameterServices::~ParameterServices() = default;

std::uint64_t ParameterServices::malformed_requests() const {
  const Endpoints& e = *endpoints_;
  return e.list.malformed_requests() + e.describe.malformed_requests() + e.get.malformed_requests() +
         e.get_types.malformed_requests() + e.set.malformed_requests() + e.set_atomically.malformed_requests();
}

}  // namespace snake_dc::runtime
