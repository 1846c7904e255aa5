// The study's command line: what each option changes in the experiment, how study.json keeps it,
// and the combinations refused with their messages.
#include <gtest/gtest.h>

#include <CLI/CLI.hpp>

#include <algorithm>

#include "../helpers/test_support.hpp"
#include "snake_dc/experiment/study_options.hpp"

using namespace snake_dc::experiment;
using namespace snake_dc::test;

namespace {

/// The options `args` give after the experiment file, parsed as snake_experiment parses them.
StudyOptions parse(std::vector<std::string> args) {
  CLI::App app;
  StudyOptions o;
  add_study_options(app, o);
  args.insert(args.begin(), source("config/experiments/peg_array.yaml"));
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments last first
  app.parse(args);
  return o;
}

}  // namespace

TEST(StudyOptions, TheCalibrationDriftReplacesTheFilesAndIsKeptInTheArguments) {
  const ExperimentConfig file = resolve_study(parse({}));
  ASSERT_TRUE(file.calibration.enabled);
  EXPECT_DOUBLE_EQ(file.calibration.drift, 120.0);  // config/experiments/peg_array.yaml
  const StudyOptions o = parse({"--calibration-drift", "2.5"});
  const ExperimentConfig short_drift = resolve_study(o);
  EXPECT_DOUBLE_EQ(short_drift.calibration.drift, 2.5);
  EXPECT_DOUBLE_EQ(short_drift.calibration.cycles, file.calibration.cycles);  // the calibration itself unchanged
  const auto args = study_arguments(o);
  const auto at = std::find(args.begin(), args.end(), "--calibration-drift");
  ASSERT_NE(at, args.end());
  EXPECT_EQ(*(at + 1), "2.5");
  // study.json rebuilds the same study from its arguments.
  std::vector<std::string> again(args.begin() + 1, args.end());
  EXPECT_DOUBLE_EQ(resolve_study(parse(again)).calibration.drift, 2.5);
  EXPECT_NE(study_file_text(short_drift, o).find("\"drift\": 2.5"), std::string::npos);
}

TEST(StudyOptions, RefusedCombinationsSayWhy) {
  EXPECT_THROW(parse({"--calibration-drift", "-1"}), CLI::ValidationError);
  try {
    resolve_study(parse({"--no-calibration", "--calibrate-on", "worlds/flat.yaml"}));
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_STREQ(e.what(), "--calibrate-on and --no-calibration exclude each other");
  }
  try {
    resolve_study(parse({"--strategies", "nc,fast"}));
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_STREQ(e.what(), "--strategies: expected nc, pdc, ndc, ds or ds_pdc, got 'fast'");
  }
  try {
    resolve_study(parse({"-p", "planner:x:=1"}));
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("-p: no node 'planner' in "), std::string::npos) << e.what();
  }
}

TEST(StudyOptions, PositionFixesReplaceTheFilesAndAreKeptInTheArgumentsAndTheStudy) {
  EXPECT_EQ(resolve_study(parse({})).position_fixes.period, 0.0) << "none unless asked";
  const StudyOptions o = parse({"--position-fixes", "5", "0.05"});
  const ExperimentConfig fixed = resolve_study(o);
  EXPECT_DOUBLE_EQ(fixed.position_fixes.period, 5.0);
  EXPECT_DOUBLE_EQ(fixed.position_fixes.sigma, 0.05);
  const auto args = study_arguments(o);
  std::vector<std::string> again(args.begin() + 1, args.end());
  EXPECT_DOUBLE_EQ(resolve_study(parse(again)).position_fixes.sigma, 0.05);
  EXPECT_NE(study_file_text(fixed, o).find("\"position_fixes\""), std::string::npos)
      << "a study with fixes is another study: its folder is not resumed by one without";
  EXPECT_EQ(study_file_text(resolve_study(parse({})), parse({})).find("position_fixes"), std::string::npos);
  EXPECT_THROW(parse({"--position-fixes", "5"}), CLI::ParseError);
  EXPECT_THROW(parse({"--position-fixes", "5", "-0.1"}), CLI::ValidationError);
  try {
    resolve_study(parse({"--position-fixes", "0", "0.05"}));
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_STREQ(e.what(), "--position-fixes: expected a period above 0 s");
  }
  try {
    resolve_study(parse({"--dds", "--position-fixes", "5", "0.05"}));
    FAIL() << "no error";
  } catch (const StudyError& e) {
    EXPECT_STREQ(e.what(), "position fixes are given in-process only (not through snake_launch)");
  }
}
