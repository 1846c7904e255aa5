// The one YAML config reader: file:line: key errors, duplicate and unknown keys refused.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>

#include "snake_dc/yaml/yaml_reader.hpp"

using snake_dc::yaml::YamlFileError;
using Reader = snake_dc::yaml::YamlReader<std::runtime_error>;

namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

/// The error text of `read(reader, root)` on a file holding `text`, without the path.
template <class Read>
std::string error_of(const std::string& text, Read read) {
  // One file per test: ctest runs the tests of this file in parallel processes.
  const std::string path =
      write(std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_reader.yaml", text);
  try {
    const YAML::Node root = Reader::load(path, "test file");
    read(Reader{path}, root);
  } catch (const std::runtime_error& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "";
}

std::string load_error(const std::string& text) {
  return error_of(text, [](const Reader&, const YAML::Node&) {});
}

}  // namespace

TEST(YamlReader, DuplicateKeysAreRefusedWithBothLines) {
  EXPECT_EQ(load_error("a: 1\nb: 2\na: 3\n"), ":3: duplicate key 'a' (first at line 1)");
  EXPECT_EQ(load_error("world:\n  pegs:\n    radius: 1\n    height: 2\n    radius: 3\n"),
            ":5: duplicate key 'world.pegs.radius' (first at line 3)");
  EXPECT_EQ(load_error("nodes:\n  - {name: a, name: b}\n"), ":2: duplicate key 'nodes[0].name' (first at line 2)");
  EXPECT_EQ(load_error("a: {x: 1}\nb: {x: 1}\n"), "");  // the same key in two maps is fine
}

TEST(YamlReader, FileProblemsNameTheFile) {
  try {
    snake_dc::yaml::load_file("/nonexistent/w.yaml", "world file");
    FAIL() << "opened a file that does not exist";
  } catch (const YamlFileError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/w.yaml: cannot open world file");
    EXPECT_EQ(e.line, 0);
  }
  const std::string syntax = load_error("a: [1, 2\nb: 3\n");
  EXPECT_EQ(syntax, ":2: YAML syntax error: end of sequence flow not found");
}

TEST(YamlReader, TypedReadsNameLineKeyAndExpectation) {
  EXPECT_EQ(error_of("x: big\n", [](const Reader& r, const YAML::Node& n) { r.number(n["x"], "x", 0, 2.5); }),
            ":1: key 'x': expected a number in [0, 2.5], got 'big'");
  EXPECT_EQ(error_of("x: .nan\n", [](const Reader& r, const YAML::Node& n) { r.number(n["x"], "x", 0, 1); }),
            ":1: key 'x': expected a number in [0, 1], got '.nan'");
  EXPECT_EQ(error_of("\nn: 2.5\n", [](const Reader& r, const YAML::Node& n) { r.integer(n["n"], "n", 1, 9); }),
            ":2: key 'n': expected a whole number in [1, 9], got '2.5'");
  EXPECT_EQ(error_of("b: maybe\n", [](const Reader& r, const YAML::Node& n) { r.boolean(n["b"], "b"); }),
            ":1: key 'b': expected true or false, got 'maybe'");
  EXPECT_EQ(error_of("s: [1]\n", [](const Reader& r, const YAML::Node& n) { r.string(n["s"], "s"); }),
            ":1: key 's': expected a string");
  EXPECT_EQ(error_of("l: 3\n", [](const Reader& r, const YAML::Node& n) { r.strings(n["l"], "l"); }),
            ":1: key 'l': expected a list of strings");
}

TEST(YamlReader, UnknownKeysAreRefusedWithTheKnownOnes) {
  EXPECT_EQ(error_of("top:\n  radius: 1\n  radios: 2\n",
                     [](const Reader& r, const YAML::Node& n) {
                       r.only(n["top"], "top", {"radius", "height"});
                     }),
            ":3: unknown key 'top.radios' (expected one of height, radius)");
  EXPECT_EQ(error_of("laucnh: {}\n", [](const Reader& r, const YAML::Node& n) { r.only(n, "", {"launch"}); }),
            ":1: unknown key 'laucnh' (expected one of launch)");
  EXPECT_EQ(error_of("top: 3\n", [](const Reader& r, const YAML::Node& n) { r.only(n["top"], "top", {"a"}); }),
            ":1: 'top' must be a map");
}
