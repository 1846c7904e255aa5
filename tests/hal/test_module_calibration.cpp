// Calibration files: defaults, ordering, and each bad file refused with its own message.
#include <gtest/gtest.h>

#include <fstream>

#include "snake_dc/hal/module_calibration.hpp"

using namespace snake_dc::hal;

namespace {
std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
std::string error_of(const std::string& text) {
  const auto path = write("cal.yaml", text);
  try {
    load_calibration(path);
  } catch (const CalibrationError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "";
}
}  // namespace

TEST(ModuleCalibration, FileLoadsWithDefaults) {
  const auto path =
      write("calibration_ok.yaml",
            "defaults: {spring_stiffness: 30.0, torque_limit: 5.0}\nmodules:\n"
            "  - {id: 11, order: 1, direction: -1}\n  - {id: 10, order: 0, zero_offset: 0.1, name: head}\n");
  const auto cal = load_calibration(path);
  ASSERT_EQ(cal.modules.size(), 2u);
  EXPECT_EQ(cal.modules[0].id, 10);  // sorted by order
  EXPECT_EQ(cal.modules[0].joint_name, "head");
  EXPECT_EQ(cal.modules[1].joint_name, "joint_02");
  EXPECT_DOUBLE_EQ(cal.modules[1].direction, -1.0);
  EXPECT_DOUBLE_EQ(cal.modules[1].spring_stiffness, 30.0);
  EXPECT_DOUBLE_EQ(cal.modules[0].torque_limit, 5.0);
}

TEST(ModuleCalibration, ErrorsNameTheProblem) {
  EXPECT_EQ(error_of("modules:\n  - {id: 1}\n  - {id: 1}\n"), ": duplicate module id 1");
  EXPECT_EQ(error_of("modules:\n  - {id: 1, order: 1}\n  - {id: 2}\n"), ": module id 2: order 1 used twice");
  EXPECT_EQ(error_of("modules:\n  - {id: 1}\n  - {id: 2, stiffnes: 3}\n"),
            ":3: unknown key 'modules[1].stiffnes' (expected one of direction, id, name, order, "
            "position_limits, spring_stiffness, torque_limit, torque_offset, velocity_limit, zero_offset)");
  EXPECT_EQ(error_of("modules:\n  - {id: 1}\n  - {id: 2, spring_stiffness: soft}\n"),
            ":3: key 'modules[1].spring_stiffness': expected a number in [0, 100000], got 'soft'");
  EXPECT_EQ(error_of("modules:\n  - {id: 1}\n  - {id: 2.5}\n"),
            ":3: key 'modules[1].id': expected a whole number in [0, 65535], got '2.5'");
  EXPECT_EQ(error_of("defaults: {torque_limit: 3}\nmodules:\n  - {id: 1, torque_limit: 2}\n  - {id: 2}\n"
                     "defaults: {torque_limit: 4}\n"),
            ":5: duplicate key 'defaults' (first at line 1)");
  EXPECT_EQ(error_of("modules:\n  - {id: 1, id: 3}\n  - {id: 2}\n"),
            ":2: duplicate key 'modules[0].id' (first at line 2)");
  EXPECT_EQ(error_of("defaults: {id: 4}\nmodules:\n  - {id: 1}\n  - {id: 2}\n"),
            ":1: key 'defaults.id': belongs to a module, not to defaults");
  EXPECT_EQ(error_of("modules:\n  - {id: 1}\n  - {id: 2}\nspares: []\n"),
            ":4: unknown key 'calibration.spares' (expected one of defaults, modules)");
  EXPECT_EQ(error_of("modules:\n  - {id: 1, direction: 2}\n  - {id: 2}\n"), ": module id 1: direction must be 1 or -1");
  EXPECT_EQ(error_of("modules: 3\n"), ": expected a map with a 'modules' list");
  EXPECT_EQ(error_of("modules:\n  - {id: 1, position_limits: [1, -1]}\n  - {id: 2}\n"),
            ": module id 1: position_limits must have min < max");
}
