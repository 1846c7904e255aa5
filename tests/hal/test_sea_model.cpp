#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "snake_dc/hal/module_calibration.hpp"
#include "snake_dc/hal/sea_module_model.hpp"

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

TEST(SeaModel, SensedTorqueIsStiffnessTimesDeflection) {
  ModuleCalibration c;
  c.spring_stiffness = 35.0;
  RawFeedback f;
  f.spring_deflection = 0.02;
  EXPECT_DOUBLE_EQ(joint_from_feedback(c, f).effort, 0.7);
  c.direction = -1.0;
  c.torque_offset = 0.1;
  EXPECT_DOUBLE_EQ(joint_from_feedback(c, f).effort, -(0.7 - 0.1));
}

TEST(SeaModel, CalibrationRoundTripsAngles) {
  ModuleCalibration c;
  c.direction = -1.0;
  c.zero_offset = 0.3;
  for (double q : {-1.2, 0.0, 0.7}) {
    RawFeedback f;
    f.output_angle = raw_position(c, q);
    EXPECT_NEAR(joint_from_feedback(c, f).position, q, 1e-15);
  }
}

TEST(SeaModel, BlockedOutputShowsThePositionLoopTorque) {
  // Output fixed at 0; motor settles where the spring balances the loop:
  // theta_m = Kp sp / (Kp + k), tau = k Kp sp / (Kp + k) (below the torque limit).
  SeaActuatorParams p;
  SeaActuatorState s;
  const double setpoint = 0.05;
  double tau = 0.0;
  for (int i = 0; i < 20000; ++i) tau = step_actuator(p, s, setpoint, 0.0, false, 0.0, 0.0, 1e-4);
  const double expected = p.spring_stiffness * p.position_gain * setpoint / (p.position_gain + p.spring_stiffness);
  EXPECT_NEAR(tau, expected, 1e-6);
  EXPECT_NEAR(tau, position_loop_torque(p, s, setpoint, 0.0), 1e-6);
  // A large set point saturates at the torque limit.
  SeaActuatorState t;
  // Saturated, only the light spring damping (zeta ~ 0.07) settles the motor: run 5 s.
  for (int i = 0; i < 50000; ++i) tau = step_actuator(p, t, 1.0, 0.0, false, 0.0, 0.0, 1e-4);
  EXPECT_NEAR(tau, p.torque_limit, 1e-6);
}

TEST(SeaModel, LimpMotorCarriesNoTorque) {
  SeaActuatorParams p;
  SeaActuatorState s{0.1, 0.0};
  double tau = 1.0;
  for (int i = 0; i < 50000; ++i) tau = step_actuator(p, s, 0.5, 0.0, true, 0.0, 0.0, 1e-4);
  EXPECT_NEAR(tau, 0.0, 1e-3);  // the motor drifts until the spring relaxes
}

TEST(SeaModel, EachLimit) {
  ModuleCalibration c;
  c.position_min = -1.0;
  c.position_max = 1.0;
  c.velocity_limit = 2.0;
  std::uint32_t limits = 0;
  double applied = 0.0;
  auto cmd = limited_command(c, 1.5, 0.0, 0.0, -1.0, limits, applied);  // no previous: not slewed
  EXPECT_EQ(limits, kLimitPosition);
  EXPECT_DOUBLE_EQ(applied, 1.0);
  cmd = limited_command(c, 0.5, 0.0, 0.2, 0.0, limits, applied);  // no time passed: stays
  EXPECT_EQ(limits, kLimitSlew);
  EXPECT_DOUBLE_EQ(applied, 0.2);
  cmd = limited_command(c, 0.5, 0.0, 0.0, 0.01, limits, applied);  // 0.5 rad in 10 ms > 2 rad/s
  EXPECT_EQ(limits, kLimitSlew);
  EXPECT_DOUBLE_EQ(applied, 0.02);
  cmd = limited_command(c, 0.0, -5.0, 0.0, 0.01, limits, applied);
  EXPECT_EQ(limits, kLimitVelocity);
  EXPECT_DOUBLE_EQ(cmd.velocity, -2.0);
  cmd = limited_command(c, 0.01, 0.0, 0.0, 0.01, limits, applied);
  EXPECT_EQ(limits, kLimitNone);
  EXPECT_EQ(cmd.torque_limit, 7.0);
}

TEST(SeaModel, CalibrationFileLoadsWithDefaults) {
  const auto path = write("ok.yaml",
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

TEST(SeaModel, CalibrationErrorsNameTheProblem) {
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
