// The rules of the parameter services (rclcpp's list/set semantics plus the lifecycle), pure.
#include <gtest/gtest.h>

#include <cfloat>

#include "rcl_interfaces/msg/ParameterType.h"
#include "snake_dc/runtime/parameter_services.hpp"

using namespace snake_dc::runtime;
namespace rm = rcl_interfaces::msg;
namespace pt = rcl_interfaces::msg::ParameterType_Constants;

namespace {

ParameterDeclarations declarations() {
  ParameterDeclarations d;
  d.add_string("strategy", "ds", "compliance strategy").one_of({"nc", "ds"}).changes_live();
  d.add_double("lateral.amplitude", 0.5, "A0, rad").range(0.0, 1.5).changes_live();
  d.add_double("lateral.mass", 1.0, "M").at_least(0.0);
  d.add_double("lateral.deep.x", 1.0, "a deeper name");
  d.add_int("module_count", 16, "modules").range(2, 256);
  d.add_bool("planar", true, "lateral only");
  d.add_double_array("gains", {1.0, 2.0}, "gains").at_least(0.0);
  d.add_string_array("names", {"a"}, "names");
  return d;
}

rm::Parameter param(const std::string& name, const ParameterValue& v) {
  rm::Parameter p;
  p.name(name);
  p.value(to_msg(v));
  return p;
}

std::string refusal(const rm::Parameter& p, State s) {
  std::string why;
  EXPECT_FALSE(accept_parameter_change(declarations(), p, s, why).has_value()) << p.name();
  return why;
}

}  // namespace

TEST(ParameterServices, ValuesRoundTripThroughTheirMessagesWithRosTypeIds) {
  const std::vector<std::pair<ParameterValue, std::uint8_t>> cases = {
      {true, pt::PARAMETER_BOOL},
      {std::int64_t{-7}, pt::PARAMETER_INTEGER},
      {0.25, pt::PARAMETER_DOUBLE},
      {std::string("ds"), pt::PARAMETER_STRING},
      {std::vector<double>{1.5, -2.0}, pt::PARAMETER_DOUBLE_ARRAY},
      {std::vector<std::string>{"x", "y"}, pt::PARAMETER_STRING_ARRAY}};
  for (const auto& [value, type] : cases) {
    const auto m = to_msg(value);
    EXPECT_EQ(m.type(), type);
    ASSERT_TRUE(from_msg(m).has_value());
    EXPECT_EQ(*from_msg(m), value);
  }
  for (std::uint8_t type : {pt::PARAMETER_NOT_SET, pt::PARAMETER_BYTE_ARRAY, pt::PARAMETER_BOOL_ARRAY,
                            pt::PARAMETER_INTEGER_ARRAY, std::uint8_t{42}}) {
    rm::ParameterValue m;
    m.type(type);
    EXPECT_FALSE(from_msg(m).has_value()) << int(type);
  }
  EXPECT_EQ(to_ros_parameter_type(ParameterType::kDoubleArray), pt::PARAMETER_DOUBLE_ARRAY);
}

TEST(ParameterServices, ListsAsRclcppDoesWithPrefixesAndDepth) {
  const auto d = declarations();
  using V = std::vector<std::string>;
  auto all = list_parameters(d, {}, 0);
  EXPECT_EQ(all.names(), (V{"gains", "lateral.amplitude", "lateral.deep.x", "lateral.mass", "module_count", "names",
                            "planar", "strategy"}));
  EXPECT_EQ(all.prefixes(), (V{"lateral", "lateral.deep"}));
  // depth 1: names with no dot; depth 2: at most one dot.
  EXPECT_EQ(list_parameters(d, {}, 1).names(), (V{"gains", "module_count", "names", "planar", "strategy"}));
  EXPECT_EQ(list_parameters(d, {}, 2).names().size(), 7u);
  auto lateral = list_parameters(d, {"lateral"}, 0);
  EXPECT_EQ(lateral.names(), (V{"lateral.amplitude", "lateral.deep.x", "lateral.mass"}));
  EXPECT_EQ(list_parameters(d, {"lateral"}, 1).names(), (V{"lateral.amplitude", "lateral.mass"}));
  EXPECT_EQ(list_parameters(d, {"planar", "lateral.deep"}, 0).names(), (V{"lateral.deep.x", "planar"}));
  EXPECT_TRUE(list_parameters(d, {"later"}, 0).names().empty());  // a prefix ends at a dot
}

TEST(ParameterServices, DescriptorsCarryTypeRangeConstraintsAndReadOnlyNow) {
  const auto d = declarations();
  const auto amplitude = to_msg(*d.find("lateral.amplitude"), false);
  EXPECT_EQ(amplitude.type(), pt::PARAMETER_DOUBLE);
  EXPECT_EQ(amplitude.description(), "A0, rad");
  ASSERT_EQ(amplitude.floating_point_range().size(), 1u);
  EXPECT_EQ(amplitude.floating_point_range()[0].from_value(), 0.0);
  EXPECT_EQ(amplitude.floating_point_range()[0].to_value(), 1.5);
  EXPECT_TRUE(amplitude.integer_range().empty());
  EXPECT_EQ(amplitude.additional_constraints(), "changes live");
  const auto mass = to_msg(*d.find("lateral.mass"), true);
  EXPECT_TRUE(mass.read_only());
  EXPECT_EQ(mass.floating_point_range()[0].to_value(), DBL_MAX);
  const auto count = to_msg(*d.find("module_count"), false);
  ASSERT_EQ(count.integer_range().size(), 1u);
  EXPECT_EQ(count.integer_range()[0].from_value(), 2);
  EXPECT_EQ(count.integer_range()[0].to_value(), 256);
  EXPECT_EQ(to_msg(*d.find("strategy"), false).additional_constraints(), "one of: nc ds; changes live");
  // read-only: only non-live parameters, only while configured.
  for (State s : {State::kUnconfigured, State::kInactive, State::kActive}) {
    EXPECT_FALSE(is_read_only(*d.find("lateral.amplitude"), s));
    EXPECT_EQ(is_read_only(*d.find("lateral.mass"), s), s != State::kUnconfigured);
  }
}

TEST(ParameterServices, AcceptsDeclaredTypedInRangeChangesAndAnIntegerForADouble) {
  std::string why;
  auto v = accept_parameter_change(declarations(), param("lateral.amplitude", 0.75), State::kActive, why);
  ASSERT_TRUE(v) << why;
  EXPECT_EQ(std::get<double>(*v), 0.75);
  v = accept_parameter_change(declarations(), param("lateral.mass", std::int64_t{3}), State::kUnconfigured, why);
  ASSERT_TRUE(v) << why;
  EXPECT_EQ(std::get<double>(*v), 3.0);  // stored as the declared double
  v = accept_parameter_change(declarations(), param("strategy", std::string("nc")), State::kInactive, why);
  ASSERT_TRUE(v) << why;
}

TEST(ParameterServices, RefusesWithTheReasonForEachRule) {
  EXPECT_EQ(refusal(param("nope", 1.0), State::kUnconfigured), "parameter 'nope' is not declared");
  rm::Parameter unset;
  unset.name("planar");
  EXPECT_EQ(refusal(unset, State::kUnconfigured), "parameter 'planar' cannot be undeclared (it is statically typed)");
  EXPECT_EQ(refusal(param("planar", std::string("yes")), State::kUnconfigured),
            "Wrong parameter type, parameter {planar} is of type {bool}, setting it to {string} is not allowed.");
  EXPECT_EQ(
      refusal(param("module_count", 3.0), State::kUnconfigured),
      "Wrong parameter type, parameter {module_count} is of type {integer}, setting it to {double} is not allowed.");
  EXPECT_EQ(refusal(param("lateral.amplitude", 2.0), State::kActive),
            "parameter 'lateral.amplitude': expected a double in [0.0, 1.5], got 2.0");
  EXPECT_EQ(refusal(param("module_count", std::int64_t{1}), State::kUnconfigured),
            "parameter 'module_count': expected an integer in [2.0, 256.0], got 1");
  EXPECT_EQ(refusal(param("strategy", std::string("pdc")), State::kActive),
            "parameter 'strategy': expected a string in {nc, ds}, got pdc");
  EXPECT_EQ(refusal(param("gains", std::vector<double>{1.0, -1.0}), State::kUnconfigured),
            "parameter 'gains': expected a double array >= 0.0, got [1.0, -1.0]");
  EXPECT_EQ(refusal(param("lateral.mass", 2.0), State::kActive),
            "parameter 'lateral.mass' is read-only while the node is active: it is read at configure (set it while "
            "unconfigured)");
  EXPECT_EQ(refusal(param("lateral.mass", 2.0), State::kInactive),
            "parameter 'lateral.mass' is read-only while the node is inactive: it is read at configure (set it "
            "while unconfigured)");
  EXPECT_EQ(refusal(param("lateral.amplitude", 0.5), State::kFinalized),
            "parameter 'lateral.amplitude' cannot be set: the node is finalized");
}
