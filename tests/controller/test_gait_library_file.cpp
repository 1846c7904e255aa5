// The gait library file: the shipped one loads and every gait runs on the SEA Snake (both planes,
// within the motor limit); a malformed file names file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/controller/gait_library_file.hpp"

using namespace snake_dc;

namespace {

std::string error_of(const std::string& text) {
  return test::config_error<controller::GaitFileError>(text,
                                                       [](const std::string& p) { controller::load_gait_library(p); });
}

}  // namespace

TEST(GaitLibraryFile, TheShippedLibraryRunsEveryGaitOnTheSeaSnake) {
  const controller::GaitLibrary library = controller::load_gait_library(test::source("config/gaits/sea_snake.yaml"));
  ASSERT_EQ(library.gaits().size(), 9u);
  controller::ControllerParams params;
  params.planar = false;
  for (const auto& gait : library.gaits()) {
    EXPECT_EQ(controller::why_not_runnable(gait, params), "") << gait.name;
    EXPECT_TRUE(controller::validate(controller::with_gait(params, gait)).empty()) << gait.name;
    EXPECT_LE(controller::peak_joint_speed(gait), 2.0 + 1e-9) << gait.name;  // the scaling rule of the file
  }
  const auto* side = library.find("sidewinding");
  ASSERT_NE(side, nullptr);
  EXPECT_DOUBLE_EQ(side->lateral.phase, M_PI / 4);
  EXPECT_DOUBLE_EQ(side->dorsal.spatial_frequency, 7.5);  // snakelib's wS 0.5 per module x 15
}

TEST(GaitLibraryFile, AMalformedFileNamesFileLineAndKey) {
  EXPECT_EQ(error_of("gaits:\n  roll:\n    lateral: {amplitude: big, spatial_frequency: 1, temporal_frequency: 1}\n"),
            ":3: key 'gaits.roll.lateral.amplitude': expected a number in [-1.5, 1.5], got 'big'");
  EXPECT_EQ(error_of("gaits:\n  roll:\n    lateral: {amplitude: 0.3, temporal_frequency: 1}\n"),
            ":3: key 'gaits.roll.lateral.spatial_frequency': is required");
  EXPECT_EQ(error_of("gaits:\n  roll:\n    lateral: {amplitude: 0.3, spatial_frequency: 1, temporal_frequency: 1}\n"
                     "    sideways: {}\n"),
            ":4: unknown key 'gaits.roll.sideways' (expected one of dorsal, lateral, summary)");
  EXPECT_EQ(error_of("gaits:\n  roll:\n    summary: a\n"), ":3: key 'gaits.roll.lateral': is required");
  EXPECT_EQ(error_of("gaits: []\n"), ":1: key 'gaits': expected a map of named gaits");
}
