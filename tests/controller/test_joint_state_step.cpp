// One controller step from a joint state: effort negated into the environment's torque, the
// startup calibration around the steps, a refused state leaving the calibration alone.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "snake_dc/controller/joint_state_step.hpp"

using namespace snake_dc::controller;

TEST(JointStateStep, IsTheCoresStepWithTheEnvironmentsTorqueMinusTheEffort) {
  ControllerParams p;
  p.strategy = Strategy::kNominal;
  DirectionalComplianceController by_hand(p), through(p);
  const int n = p.module_count;
  Eigen::VectorXd angles(n), torques(n), scratch_angles(n), scratch_torques(n);
  std::vector<double> position(static_cast<std::size_t>(n)), effort(static_cast<std::size_t>(n));
  StartupCalibration none;
  for (int k = 0; k < 400; ++k) {
    const double t = 0.005 * k;
    for (int i = 0; i < n; ++i) {
      position[static_cast<std::size_t>(i)] = 0.1 * std::sin(0.3 * i - t);
      effort[static_cast<std::size_t>(i)] = 0.8 * std::cos(0.5 * i + 2 * t);
      angles[i] = position[static_cast<std::size_t>(i)];
      torques[i] = -effort[static_cast<std::size_t>(i)];
    }
    ASSERT_EQ(by_hand.step(t, angles, torques), StepStatus::kOk);
    const auto r =
        step_from_joint_state(through, none, t, position.data(), effort.data(), scratch_angles, scratch_torques);
    ASSERT_EQ(r.status, StepStatus::kOk);
    EXPECT_FALSE(r.calibration_began);
    for (int i = 0; i < n; ++i) ASSERT_EQ(through.setpoints()[i], by_hand.setpoints()[i]) << "step " << k;
  }
  // The effort's sign matters: the same torques un-negated give other set points.
  DirectionalComplianceController flipped(p);
  for (int k = 0; k < 400; ++k) {
    const double t = 0.005 * k;
    for (int i = 0; i < n; ++i) {
      position[static_cast<std::size_t>(i)] = 0.1 * std::sin(0.3 * i - t);
      effort[static_cast<std::size_t>(i)] = -0.8 * std::cos(0.5 * i + 2 * t);
    }
    step_from_joint_state(flipped, none, t, position.data(), effort.data(), scratch_angles, scratch_torques);
  }
  EXPECT_NE(flipped.setpoints()[0], through.setpoints()[0]);
}

TEST(JointStateStep, CalibrationBeginsAtTheFirstStepAndEndsAtItsDurationNotOnARefusedStep) {
  ControllerParams p;
  DirectionalComplianceController core(p);
  StartupCalibration calibration(1.0);
  const int n = p.module_count;
  Eigen::VectorXd angles(n), torques(n);
  std::vector<double> position(static_cast<std::size_t>(n), 0.0), effort(static_cast<std::size_t>(n), 0.0);
  auto r = step_from_joint_state(core, calibration, 0.0, position.data(), effort.data(), angles, torques);
  EXPECT_TRUE(r.calibration_began);
  EXPECT_FALSE(r.calibration_ended);
  EXPECT_TRUE(core.calibrating());
  r = step_from_joint_state(core, calibration, 0.5, position.data(), effort.data(), angles, torques);
  EXPECT_FALSE(r.calibration_began);
  EXPECT_FALSE(r.calibration_ended);
  // Due at 1 s, but the state is refused (NaN): no step, and the calibration goes on.
  position[3] = NAN;
  r = step_from_joint_state(core, calibration, 1.0, position.data(), effort.data(), angles, torques);
  EXPECT_NE(r.status, StepStatus::kOk);
  EXPECT_FALSE(r.calibration_ended);
  EXPECT_TRUE(core.calibrating());
  position[3] = 0.0;
  r = step_from_joint_state(core, calibration, 1.005, position.data(), effort.data(), angles, torques);
  EXPECT_EQ(r.status, StepStatus::kOk);
  EXPECT_TRUE(r.calibration_ended);
  EXPECT_FALSE(core.calibrating());
  EXPECT_TRUE(calibration.done());
}
