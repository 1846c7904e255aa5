// The joystick mapping file: the shipped one reads as snakelib's Logitech Dual Action indices;
// a malformed one names file, line and key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../helpers/test_support.hpp"
#include "snake_dc/controller/joy_mapping_file.hpp"

using namespace snake_dc;

namespace {

std::string error_of(const std::string& text) {
  return test::config_error<controller::GaitFileError>(text,
                                                       [](const std::string& p) { controller::load_joy_mapping(p); });
}

}  // namespace

TEST(JoyMappingFile, TheShippedMappingIsTheDualActionsLeftStickAndBumper) {
  const auto m = controller::load_joy_mapping(test::source("config/teleop/joy_logitech_dual_action.yaml"));
  EXPECT_EQ(m.enable_button, 4);
  EXPECT_EQ(m.axis_linear_x, 1);
  EXPECT_EQ(m.axis_angular_z, 0);
  EXPECT_EQ(m.axis_linear_y, 2);
  EXPECT_EQ(m.scale_linear_x, 1.0);
}

TEST(JoyMappingFile, AMalformedFileNamesFileLineAndKey) {
  EXPECT_EQ(error_of("joy:\n  linear_x: {axis: 1}\n"),
            ":2: key 'joy.enable_button': is required (the button held to drive)");
  EXPECT_EQ(error_of("joy:\n  enable_button: 4\n  linear_x: {axis: -1}\n"),
            ":3: key 'joy.linear_x.axis': expected a whole number in [0, 63], got '-1'");
  EXPECT_EQ(error_of("joy:\n  enable_button: 4\n  yaw: {axis: 1}\n"),
            ":3: unknown key 'joy.yaw' (expected one of angular_z, enable_button, linear_x, linear_y)");
  const auto m = [] {
    const std::string path = (std::filesystem::temp_directory_path() / (test::fresh("joy_ok") + ".yaml")).string();
    std::ofstream(path) << "joy:\n  enable_button: 0\n  angular_z: {axis: 3, scale: -0.5}\n";
    return controller::load_joy_mapping(path);
  }();
  EXPECT_EQ(m.axis_linear_x, -1);  // absent: unused
  EXPECT_EQ(m.axis_angular_z, 3);
  EXPECT_EQ(m.scale_angular_z, -0.5);
}
