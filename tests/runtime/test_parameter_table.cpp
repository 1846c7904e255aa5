#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <string_view>

#include "snake_dc/runtime/parameter_table.hpp"

using namespace snake_dc::runtime;

namespace {

enum class Colour { kRed, kBlue };
std::string_view to_string(Colour c) { return c == Colour::kRed ? "red" : "blue"; }

struct Inner {
  double gain = 2.5;
  std::optional<double> limit;
};
struct Settings {
  bool enabled = true;
  int count = 16;
  std::uint64_t seed = 7;
  std::string name = "snake";
  Colour colour = Colour::kBlue;
  Inner inner;
  std::vector<double> weights{1.0, 2.0};
};

ParameterTable<Settings> table() {
  ParameterTable<Settings> t;
  t.add(
      "enabled", [](auto& s) -> auto& { return s.enabled; }, "on");
  t.add(
       "count", [](auto& s) -> auto& { return s.count; }, "modules")
      .range(2.0, 256.0);
  t.add(
       "seed", [](auto& s) -> auto& { return s.seed; }, "seed")
      .at_least(0.0);
  t.add(
      "name", [](auto& s) -> auto& { return s.name; }, "name");
  t.add_enum(
       "colour", [](auto& s) -> auto& { return s.colour; }, "colour", std::vector<Colour>{Colour::kRed, Colour::kBlue})
      .changes_live();
  t.add(
       "inner.gain", [](auto& s) -> auto& { return s.inner.gain; }, "gain, N·m/rad")
      .changes_live();
  t.add(
      "inner.limit", [](auto& s) -> auto& { return s.inner.limit; }, "limit, rad (.nan: none)");
  t.add(
      "weights", [](auto& s) -> auto& { return s.weights; }, "weights");
  return t;
}

}  // namespace

TEST(ParameterTable, DeclaresEachMemberWithItsTypeDefaultAndBounds) {
  Settings defaults;
  defaults.count = 12;
  const ParameterDeclarations d = table().declarations(defaults);
  ASSERT_EQ(d.all().size(), 8u);
  EXPECT_EQ(d.find("enabled")->type, ParameterType::kBool);
  EXPECT_EQ(d.find("count")->type, ParameterType::kInteger);
  EXPECT_EQ(std::get<std::int64_t>(*d.find("count")->default_value), 12);
  EXPECT_EQ(*d.find("count")->min, 2.0);
  EXPECT_EQ(*d.find("count")->max, 256.0);
  EXPECT_EQ(d.find("seed")->type, ParameterType::kInteger);
  EXPECT_EQ(std::get<std::string>(*d.find("colour")->default_value), "blue");
  EXPECT_EQ(d.find("colour")->choices, (std::vector<std::string>{"red", "blue"}));
  EXPECT_TRUE(d.find("colour")->live);
  EXPECT_FALSE(d.find("name")->live);
  EXPECT_EQ(d.find("inner.gain")->description, "gain, N·m/rad");
  EXPECT_TRUE(std::isnan(std::get<double>(*d.find("inner.limit")->default_value)));  // unset optional
  EXPECT_EQ(d.find("weights")->type, ParameterType::kDoubleArray);
}

TEST(ParameterTable, ReadsLoadedParametersIntoTheMembers) {
  const auto t = table();
  const Parameters p = Parameters::load(t.declarations(), {}, "/snake/x",
                                        {"enabled:=false", "count:=4", "seed:=99", "name:=eel", "colour:=red",
                                         "inner.gain:=0.5", "inner.limit:=1.25", "weights:=[3.0]"});
  const Settings s = t.read(p);
  EXPECT_FALSE(s.enabled);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.seed, 99u);
  EXPECT_EQ(s.name, "eel");
  EXPECT_EQ(s.colour, Colour::kRed);
  EXPECT_EQ(s.inner.gain, 0.5);
  ASSERT_TRUE(s.inner.limit.has_value());
  EXPECT_EQ(*s.inner.limit, 1.25);
  EXPECT_EQ(s.weights, std::vector<double>{3.0});
  // Defaults round-trip, and .nan reads back as "unset".
  const Settings d = t.read(Parameters::defaults(t.declarations()));
  EXPECT_EQ(d.count, 16);
  EXPECT_FALSE(d.inner.limit.has_value());
  // The table's checks are the descriptors': out of range is refused by the loader, naming the key.
  EXPECT_THROW(Parameters::load(t.declarations(), {}, "/snake/x", {"count:=1"}), ParameterError);
  EXPECT_THROW(Parameters::load(t.declarations(), {}, "/snake/x", {"colour:=green"}), ParameterError);
}

TEST(ParameterTable, AppliesLiveChangesAndRefusesTheOthers) {
  const auto t = table();
  Settings s;
  t.apply_live({{"colour", std::string("red")}, {"inner.gain", 9.0}}, s);
  EXPECT_EQ(s.colour, Colour::kRed);
  EXPECT_EQ(s.inner.gain, 9.0);
  try {
    t.apply_live({{"count", std::int64_t{3}}}, s);
    FAIL() << "a configure-time parameter was applied live";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "parameter 'count' does not change live");
  }
  EXPECT_EQ(s.count, 16);
  EXPECT_THROW(t.apply_live({{"nope", 1.0}}, s), std::invalid_argument);
}

TEST(ParameterTable, RefusesANameTwice) {
  ParameterTable<Settings> t;
  t.add(
      "count", [](auto& s) -> auto& { return s.count; }, "modules");
  try {
    t.add(
        "count", [](auto& s) -> auto& { return s.count; }, "again");
    FAIL();
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "parameter 'count' is in the table twice");
  }
}
