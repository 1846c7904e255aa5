// Every executable answers --help (exit 0, its usage on stdout) and refuses an unknown option
// (exit 2, the error and the usage line), as the README promises a new user.
#include <gtest/gtest.h>

#include <filesystem>

#include "../helpers/test_support.hpp"

using snake_dc::test::built;
using snake_dc::test::run_command;

namespace {
const std::vector<std::string> kExecutables = {"snake_controller", "snake_hal",    "snake_foxglove_bridge", "snake_sim",
                                               "snakectl",         "snake_launch", "snake_experiment",      "sim_rtf"};
}  // namespace

TEST(CommandLines, EveryExecutableAnswersHelp) {
  for (const std::string& name : kExecutables) {
    if (!std::filesystem::exists(built(name))) continue;  // benchmarks off (SNAKE_DC_BUILD_BENCHMARKS)
    std::string out;
    EXPECT_EQ(run_command({built(name), "--help"}, out), 0) << name << "\n" << out;
    EXPECT_NE(out.find("Usage: " + name + " "), std::string::npos) << out;
    EXPECT_NE(out.find("-h,--help"), std::string::npos) << out;
  }
  if (!std::filesystem::exists(built("control_step"))) return;
  std::string out;
  EXPECT_EQ(run_command({built("control_step"), "--help"}, out), 0) << out;  // Google Benchmark's
  EXPECT_NE(out.find("--benchmark_filter"), std::string::npos) << out;
}

TEST(CommandLines, EveryExecutableRefusesAnUnknownOptionWithExitTwo) {
  for (const std::string& name : kExecutables) {
    if (!std::filesystem::exists(built(name))) continue;
    std::string out;
    // A positional is given where one is required, so the unknown option is the only problem.
    std::vector<std::string> argv = {built(name)};
    if (name == "snake_launch" || name == "snake_experiment" || name == "sim_rtf")
      argv.push_back(snake_dc::test::source("README.md"));  // exists; never read
    if (name == "snakectl") argv.insert(argv.end(), {"node", "list"});
    argv.push_back("--frobnicate");
    EXPECT_EQ(run_command(argv, out), 2) << name << "\n" << out;
    EXPECT_NE(out.find(name + ": The following argument"), std::string::npos) << out;
    EXPECT_NE(out.find("--frobnicate"), std::string::npos) << out;
    EXPECT_NE(out.find("usage: " + name), std::string::npos) << out;
  }
  if (!std::filesystem::exists(built("control_step"))) return;
  std::string out;
  EXPECT_EQ(run_command({built("control_step"), "--frobnicate"}, out), 2) << out;
}
