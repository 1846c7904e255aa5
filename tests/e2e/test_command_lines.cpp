// Every executable answers --help (exit 0, its usage on stdout) and refuses an unknown option
// (exit 2, the error and the usage line), as the README promises a new user.
#include <gtest/gtest.h>

#include <filesystem>

#include "../helpers/test_support.hpp"

using snake_dc::test::built;
using snake_dc::test::run_command;

namespace {
const std::vector<std::pair<std::string, std::string>> kExecutables = {
    {"components/controller/snake_controller", "snake_controller"},
    {"hal/component/snake_hal", "snake_hal"},
    {"components/foxglove_bridge/snake_foxglove_bridge", "snake_foxglove_bridge"},
    {"sim/component/snake_sim", "snake_sim"},
    {"tools/snakectl", "snakectl"},
    {"tools/snake_launch", "snake_launch"},
    {"tools/snake_experiment", "snake_experiment"},
    {"benchmarks/sim_rtf", "sim_rtf"},
};
}  // namespace

TEST(CommandLines, EveryExecutableAnswersHelp) {
  for (const auto& [path, name] : kExecutables) {
    if (!std::filesystem::exists(built(path))) continue;  // benchmarks off (SNAKE_DC_BUILD_BENCHMARKS)
    std::string out;
    EXPECT_EQ(run_command({built(path), "--help"}, out), 0) << name << "\n" << out;
    EXPECT_NE(out.find("Usage: " + name + " "), std::string::npos) << out;
    EXPECT_NE(out.find("-h,--help"), std::string::npos) << out;
  }
  if (!std::filesystem::exists(built("benchmarks/control_step"))) return;
  std::string out;
  EXPECT_EQ(run_command({built("benchmarks/control_step"), "--help"}, out), 0) << out;  // Google Benchmark's
  EXPECT_NE(out.find("--benchmark_filter"), std::string::npos) << out;
}

TEST(CommandLines, EveryExecutableRefusesAnUnknownOptionWithExitTwo) {
  for (const auto& [path, name] : kExecutables) {
    if (!std::filesystem::exists(built(path))) continue;
    std::string out;
    // A positional is given where one is required, so the unknown option is the only problem.
    std::vector<std::string> argv = {built(path)};
    if (name == "snake_launch" || name == "snake_experiment" || name == "sim_rtf")
      argv.push_back(snake_dc::test::source("README.md"));  // exists; never read
    if (name == "snakectl") argv.insert(argv.end(), {"node", "list"});
    argv.push_back("--frobnicate");
    EXPECT_EQ(run_command(argv, out), 2) << name << "\n" << out;
    EXPECT_NE(out.find(name + ": The following argument"), std::string::npos) << out;
    EXPECT_NE(out.find("--frobnicate"), std::string::npos) << out;
    EXPECT_NE(out.find("usage: " + name), std::string::npos) << out;
  }
  if (!std::filesystem::exists(built("benchmarks/control_step"))) return;
  std::string out;
  EXPECT_EQ(run_command({built("benchmarks/control_step"), "--frobnicate"}, out), 2) << out;
}
