// Module frame <-> joint frame, and the command limiter.
#include <gtest/gtest.h>

#include "snake_dc/hal/joint_mapping.hpp"

using namespace snake_dc::hal;
using namespace snake_dc::modules;
using snake_dc::modules::RawFeedback;

TEST(JointMapping, SensedTorqueIsStiffnessTimesDeflection) {
  ModuleCalibration c;
  c.spring_stiffness = 35.0;
  RawFeedback f;
  f.spring_deflection = 0.02;
  EXPECT_DOUBLE_EQ(joint_from_feedback(c, f).effort, 0.7);
  c.direction = -1.0;
  c.torque_offset = 0.1;
  EXPECT_DOUBLE_EQ(joint_from_feedback(c, f).effort, -(0.7 - 0.1));
}

TEST(JointMapping, CalibrationRoundTripsAngles) {
  ModuleCalibration c;
  c.direction = -1.0;
  c.zero_offset = 0.3;
  for (double q : {-1.2, 0.0, 0.7}) {
    RawFeedback f;
    f.output_angle = raw_position(c, q);
    EXPECT_NEAR(joint_from_feedback(c, f).position, q, 1e-15);
  }
}

TEST(JointMapping, EachLimit) {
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
