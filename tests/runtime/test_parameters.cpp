#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "snake_dc/runtime/parameters.hpp"

using namespace snake_dc::runtime;

namespace {

ParameterDeclarations declarations() {
  ParameterDeclarations d;
  d.add_string("strategy", "ds", "strategy").one_of({"nc", "pdc", "ndc", "ds"});
  d.add_double("lateral.stiffness", 5.0, "K, N·m/rad").at_least(0.0);
  d.add_int("module_count", 16, "modules").range(2.0, 256.0);
  d.add_bool("planar", true, "planar");
  d.add_double_array("ids", std::vector<double>{}, "ids");
  d.add_string("world", "", "world file (required)").required();
  return d;
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string issues_of(const std::vector<std::string>& files, const std::vector<std::string>& overrides = {}) {
  try {
    Parameters::load(declarations(), files, "/snake/controller", overrides);
  } catch (const ParameterError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Parameters, LoadsNestedMapsWildcardAndOverridesInOrder) {
  const auto file = write("ok.yaml",
                          "/**:\n  ros__parameters:\n    planar: false\n    world: flat\n"
                          "controller:\n  ros__parameters:\n    strategy: nc\n    lateral:\n"
                          "      stiffness: 7\n    ids: [1, 2.5]\n"
                          "other_node:\n  ros__parameters:\n    unknown_here: 1\n");
  const auto p = Parameters::load(declarations(), {file}, "/snake/controller", {"strategy:=pdc"});
  EXPECT_EQ(p.get_string("strategy"), "pdc");                // override wins over the file
  EXPECT_DOUBLE_EQ(p.get_double("lateral.stiffness"), 7.0);  // integer accepted for a double
  EXPECT_FALSE(p.get_bool("planar"));
  EXPECT_EQ(p.get_int("module_count"), 16);  // default
  EXPECT_FALSE(p.is_set("module_count"));
  EXPECT_TRUE(p.is_set("planar"));
  EXPECT_EQ(p.get_double_array("ids"), (std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(p.get_string("world"), "flat");
  // The record round-trips.
  const auto record = write("record.yaml", p.to_yaml("controller"));
  const auto again = Parameters::load(declarations(), {record}, "/snake/controller");
  EXPECT_EQ(again.values(), p.values());
}

TEST(Parameters, UnknownKeyNamesFileLineAndKey) {
  const auto f = write("unknown.yaml", "controller:\n  ros__parameters:\n    world: w\n    stifness: 3\n");
  EXPECT_EQ(issues_of({f}), f + ":4: parameter 'stifness': unknown parameter (not declared by this node)");
}

TEST(Parameters, WrongTypeNamesExpectation) {
  const auto f =
      write("type.yaml", "controller:\n  ros__parameters:\n    world: w\n    lateral:\n      stiffness: soft\n");
  EXPECT_EQ(issues_of({f}), f + ":5: parameter 'lateral.stiffness': expected a double >= 0.0, got 'soft'");
  const auto g = write("type2.yaml", "controller:\n  ros__parameters:\n    world: w\n    planar: 3\n");
  EXPECT_EQ(issues_of({g}), g + ":4: parameter 'planar': expected a bool, got '3'");
  const auto h = write("type3.yaml", "controller:\n  ros__parameters:\n    world: w\n    module_count: \"16\"\n");
  EXPECT_EQ(issues_of({h}), h + ":4: parameter 'module_count': expected an integer in [2.0, 256.0], got '16'");
}

TEST(Parameters, OutOfRangeAndNotAChoice) {
  const auto f =
      write("range.yaml", "controller:\n  ros__parameters:\n    world: w\n    module_count: 1\n    strategy: fast\n");
  EXPECT_EQ(issues_of({f}), f + ":4: parameter 'module_count': expected an integer in [2.0, 256.0], got '1'\n" + f +
                                ":5: parameter 'strategy': expected a string in {nc, pdc, ndc, ds}, got 'fast'");
}

TEST(Parameters, MissingRequired) {
  EXPECT_EQ(issues_of({}),
            "<parameters>: parameter 'world': required parameter is missing "
            "(expected a string: world file (required))");
}

TEST(Parameters, FileNotFound) {
  EXPECT_EQ(issues_of({"/nonexistent/p.yaml"}, {"world:=w"}),
            "/nonexistent/p.yaml: cannot open parameter file (does it exist and is it readable?)");
}

TEST(Parameters, YamlSyntaxErrorHasLine) {
  const auto f = write("syntax.yaml", "controller:\n  ros__parameters:\n    world: [w\n    planar: true\n");
  const std::string text = issues_of({f}, {"world:=w"});
  EXPECT_EQ(text.rfind(f + ":", 0), 0u) << text;
  EXPECT_NE(text.find("YAML syntax error"), std::string::npos) << text;
}

TEST(Parameters, MissingRosParametersKey) {
  const auto f = write("noros.yaml", "controller:\n  world: w\n");
  EXPECT_EQ(issues_of({f}, {"world:=w"}), f + ":1: expected 'ros__parameters:' under 'controller'");
}

TEST(Parameters, BadOverride) {
  EXPECT_EQ(issues_of({}, {"world:=w", "planar=true"}), "<command line>: override 'planar=true': expected key:=value");
  EXPECT_EQ(issues_of({}, {"world:=w", "planar:=maybe"}),
            "<command line>: parameter 'planar': expected a bool, got 'maybe'");
}

TEST(Parameters, NanIsRejectedForDoubles) {
  EXPECT_EQ(issues_of({}, {"world:=w", "lateral.stiffness:=.nan"}),
            "<command line>: parameter 'lateral.stiffness': expected a double >= 0.0, got '.nan'");
}

TEST(Parameters, AllIssuesReportedTogether) {
  const auto f = write("many.yaml", "controller:\n  ros__parameters:\n    a: 1\n    b: 2\n");
  const std::string text = issues_of({f});
  EXPECT_NE(text.find("'a'"), std::string::npos);
  EXPECT_NE(text.find("'b'"), std::string::npos);
  EXPECT_NE(text.find("'world'"), std::string::npos);
}

TEST(Parameters, DuplicateKeyIsRefusedWithBothLines) {
  const auto f = write("dup.yaml",
                       "controller:\n  ros__parameters:\n    world: w\n    lateral:\n      stiffness: 3\n"
                       "      stiffness: 4\n");
  EXPECT_EQ(issues_of({f}, {"world:=w"}),
            f + ":6: duplicate key 'controller.ros__parameters.lateral.stiffness' (first at line 5)");
  const auto g = write("dup_section.yaml",
                       "controller:\n  ros__parameters:\n    world: w\n"
                       "controller:\n  ros__parameters:\n    world: v\n");
  EXPECT_EQ(issues_of({g}, {"world:=w"}), g + ":4: duplicate key 'controller' (first at line 1)");
}

TEST(Parameters, SectionsAsRos2ParameterFilesAllow) {
  const auto f = write("sections.yaml",
                       "/**:\n  ros__parameters:\n    world: everyone\n"
                       "/snake/**:\n  ros__parameters:\n    planar: false\n"
                       "/snake/controller:\n  ros__parameters:\n    strategy: pdc\n"
                       "/other/controller:\n  ros__parameters:\n    strategy: nc\n");
  const auto p = Parameters::load(declarations(), {f}, "/snake/controller");
  EXPECT_EQ(p.get_string("world"), "everyone");
  EXPECT_FALSE(p.get_bool("planar"));
  EXPECT_EQ(p.get_string("strategy"), "pdc");  // not /other/controller's
  EXPECT_TRUE(p.warnings().empty());
}

TEST(Parameters, FileWithNoSectionForTheNodeIsAWarningNamingFileAndNode) {
  const auto f = write("elsewhere.yaml", "hal:\n  ros__parameters:\n    rate: 5\n");
  const auto p = Parameters::load(declarations(), {f}, "/snake/controller", {"world:=w"});
  ASSERT_EQ(p.warnings().size(), 1u);
  EXPECT_EQ(p.warnings()[0].to_string(),
            f + ": no section for node '/snake/controller' (expected '/**:', '/snake/controller:' or "
                "'controller:'), so the file sets nothing for it");
  EXPECT_FALSE(p.is_set("strategy"));
}

TEST(Parameters, OnlyRosParametersUnderANodeSection) {
  const auto f =
      write("extra.yaml", "controller:\n  ros__parameters:\n    world: w\n  parameters:\n    planar: false\n");
  EXPECT_EQ(issues_of({f}), f + ":4: unknown key 'parameters' under 'controller' (expected only 'ros__parameters')");
}

TEST(Parameters, FileIssuesWithoutDeclarations) {
  const auto ok = write("ok_shape.yaml", "anyone:\n  ros__parameters:\n    anything: 1\n");
  EXPECT_TRUE(parameter_file_issues(ok).empty());
  const auto bad = write("bad_shape.yaml", "anyone:\n  ros__parameters:\n    a: 1\n    a: 2\n");
  const auto issues = parameter_file_issues(bad);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].to_string(), bad + ":4: duplicate key 'anyone.ros__parameters.a' (first at line 3)");
}
