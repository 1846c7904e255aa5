// The command-line convention of every executable (CLI11): help, errors and the ROS 2 forms.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "snake_dc/runtime/command_line.hpp"
#include "snake_dc/runtime/component_main.hpp"

using namespace snake_dc::runtime;

namespace {

/// Parses `words` (argv[0] is "snake_x") as a component's command line.
struct Parsed {
  std::optional<int> code;
  ComponentArguments args;
  std::string out, err;
};

Parsed parse(std::vector<std::string> words) {
  words.insert(words.begin(), "/some/dir/snake_x");
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  Parsed p;
  p.args.options.name = "x";
  ::testing::internal::CaptureStdout();
  ::testing::internal::CaptureStderr();
  p.code = parse_component_arguments(static_cast<int>(argv.size()), argv.data(), p.args);
  p.out = ::testing::internal::GetCapturedStdout();
  p.err = ::testing::internal::GetCapturedStderr();
  return p;
}

std::string existing_file() {
  const std::string path =
      ::testing::TempDir() + ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_params.yaml";
  std::ofstream(path) << "/**:\n  ros__parameters: {}\n";
  return path;
}

}  // namespace

TEST(CommandLine, Ros2FormsSetNamespaceNameFilesAndOverrides) {
  const std::string f = existing_file();
  const auto p = parse({"--ros-args", "-p", "a:=1", "--params-file", f, "-r", "__ns:=/robot", "-r", "__node:=ctl", "-p",
                        "b.c:=[1, 2]", "--"});
  ASSERT_FALSE(p.code) << p.err;
  EXPECT_EQ(p.args.options.ns, "/robot");
  EXPECT_EQ(p.args.options.name, "ctl");
  EXPECT_EQ(p.args.options.param_files, std::vector<std::string>{f});
  EXPECT_EQ(p.args.options.overrides, (std::vector<std::string>{"a:=1", "b.c:=[1, 2]"}));
}

TEST(CommandLine, ShortFormsStillWork) {
  const std::string f = existing_file();
  const auto p =
      parse({"--params", f, "--params", f, "--namespace", "/n", "--name", "hal", "--autostart", "-p", "k:=v"});
  ASSERT_FALSE(p.code) << p.err;
  EXPECT_EQ(p.args.options.ns, "/n");
  EXPECT_EQ(p.args.options.name, "hal");
  EXPECT_EQ(p.args.options.param_files.size(), 2u);
  EXPECT_TRUE(p.args.autostart);
  EXPECT_FALSE(p.args.print_parameters);
}

TEST(CommandLine, HelpListsEveryOptionAndExitsZero) {
  for (const char* flag : {"--help", "-h"}) {
    const auto p = parse({flag});
    ASSERT_TRUE(p.code);
    EXPECT_EQ(*p.code, 0);
    EXPECT_EQ(p.out.find("Usage: snake_x [OPTIONS]"), p.out.find('\n') + 1) << p.out;  // after the description
    for (const char* option : {"--ros-args", "--params-file", "-p,--param", "-r,--remap", "--log-level",
                               "-n,--namespace", "--name", "--autostart", "--print-parameters"})
      EXPECT_NE(p.out.find(option), std::string::npos) << option << "\n" << p.out;
    EXPECT_EQ(p.err, "");
  }
}

TEST(CommandLine, BadLinesExitTwoWithTheErrorAndTheUsageLine) {
  const std::string tail = "\nusage: snake_x [OPTIONS]\nRun with --help for more information.\n";
  auto expect = [&](std::vector<std::string> words, const std::string& error) {
    const auto p = parse(words);
    ASSERT_TRUE(p.code);
    EXPECT_EQ(*p.code, 2);
    EXPECT_EQ(p.err, "snake_x: " + error + tail);
  };
  expect({"--frobnicate"}, "The following argument was not expected: --frobnicate");
  expect({"--name"}, "--name: 1 required TEXT missing");
  expect({"--params-file", "/nonexistent/p.yaml"}, "--params-file: File does not exist: /nonexistent/p.yaml");
  expect({"--log-level", "loud"}, "--log-level: loud not in {debug,info,warn,error}");
  const auto remap = parse({"-r", "joint_states:=/js"});
  ASSERT_TRUE(remap.code);
  EXPECT_EQ(*remap.code, 2);
  EXPECT_EQ(remap.err,
            "snake_x: remap 'joint_states:=/js': expected __ns:=/namespace or __node:=name "
            "(topic remapping is not supported)\nusage: snake_x [OPTIONS]\n");
}

TEST(CommandLine, RemapsApplyInOrder) {
  std::string ns = "/a", name = "b";
  apply_remaps({"__ns:=/x", "__name:=y", "__node:=z"}, ns, name);
  EXPECT_EQ(ns, "/x");
  EXPECT_EQ(name, "z");
  EXPECT_THROW(apply_remaps({"__ns:="}, ns, name), std::invalid_argument);
}
