#include <gtest/gtest.h>

#include <cmath>

#include "snake_dc/hal/hal_core.hpp"

using namespace snake_dc::hal;
using namespace snake_dc::modules;

namespace {

FeedbackFrame frame_for(const RobotCalibration& cal, std::uint64_t seq, std::int64_t stamp_ns) {
  FeedbackFrame f;
  f.sequence = seq;
  f.stamp_ns = stamp_ns;
  for (auto it = cal.modules.rbegin(); it != cal.modules.rend(); ++it) {  // any order on the bus
    RawFeedback r;
    r.id = it->id;
    r.output_angle = 0.01 * it->order;
    r.spring_deflection = 0.001 * it->order;
    f.modules.push_back(r);
  }
  return f;
}

struct Fixture : ::testing::Test {
  RobotCalibration cal = default_calibration(4);
  HalCore core{cal, HalParams{}};
  JointStates states;
  std::string error;
  std::optional<CommandFrame> safe;
  CommandFrame out;
};

}  // namespace

TEST_F(Fixture, FeedbackBecomesJointStatesInBodyOrder) {
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 1, 1000), 0.0, states, error, safe));
  ASSERT_EQ(states.position.size(), 4u);
  EXPECT_DOUBLE_EQ(states.position[3], 0.03);
  EXPECT_DOUBLE_EQ(states.effort[2], 35.0 * 0.002);
  ASSERT_TRUE(safe.has_value());  // inactive: answered with hold at once
  EXPECT_EQ(safe->modules[0].mode, ModuleMode::kHold);
  EXPECT_EQ(safe->feedback_sequence, 1u);
}

TEST_F(Fixture, MissingExtraAndDuplicateModules) {
  auto f = frame_for(cal, 1, 1);
  f.modules.pop_back();                    // id 1 missing
  f.modules.push_back(f.modules.front());  // id 4 twice
  RawFeedback stranger;
  stranger.id = 99;
  f.modules.push_back(stranger);
  const auto problems = core.check_modules(f);
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_EQ(problems[0], "missing module ids: 1");
  EXPECT_EQ(problems[1], "unexpected module ids: 99");
  EXPECT_EQ(problems[2], "duplicate module ids: 4");
  EXPECT_FALSE(core.on_feedback(f, 0.0, states, error, safe));
  EXPECT_EQ(error, "missing module ids: 1; unexpected module ids: 99; duplicate module ids: 4");
}

TEST_F(Fixture, CommandsForwardedOnlyWhenActiveAndMatchedToTheirFeedback) {
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 7, 5000), 0.0, states, error, safe));
  EXPECT_EQ(core.on_command(5000, {0, 0.01, 0.02, 0.03}, {}, 0.001, out), CommandResult::kNotActive);
  core.set_active(true);
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 8, 6000), 0.01, states, error, safe));
  EXPECT_FALSE(safe.has_value());
  ASSERT_EQ(core.on_command(5000, {0, 0.01, 0.02, 0.03}, {}, 0.011, out), CommandResult::kForwarded);
  EXPECT_EQ(out.feedback_sequence, 7u);  // the stamp names the feedback it answers
  ASSERT_EQ(core.on_command(6000, {0, 0.01, 0.02, 0.03}, {}, 0.012, out), CommandResult::kForwarded);
  EXPECT_EQ(out.feedback_sequence, 8u);
  EXPECT_EQ(out.modules[2].mode, ModuleMode::kPosition);
  EXPECT_DOUBLE_EQ(out.modules[2].position, 0.02);
  EXPECT_EQ(core.counters().commands_forwarded, 2u);
  EXPECT_EQ(core.counters().commands_received, 3u);  // the one while inactive too
}

TEST_F(Fixture, EachRejectedCommandKindIsCountedAndNothingIsWritten) {
  core.set_active(true);
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 1, 1), 0.0, states, error, safe));
  out.modules.clear();
  EXPECT_EQ(core.on_command(1, {0, NAN, 0, 0}, {}, 0.0, out), CommandResult::kRejectedNonFinite);
  EXPECT_EQ(core.on_command(1, {0, 0, 0, 0}, {0, 0, INFINITY, 0}, 0.0, out), CommandResult::kRejectedNonFinite);
  EXPECT_EQ(core.on_command(1, {0, 0, 0}, {}, 0.0, out), CommandResult::kRejectedWrongLength);
  EXPECT_EQ(core.on_command(1, {0, 0, 0, 0}, {0, 0}, 0.0, out), CommandResult::kRejectedWrongLength);
  EXPECT_TRUE(out.modules.empty());
  EXPECT_EQ(core.counters().rejected_non_finite, 2u);
  EXPECT_EQ(core.counters().rejected_wrong_length, 2u);
  EXPECT_EQ(core.counters().commands_forwarded, 0u);
  EXPECT_EQ(core.counters().commands_received, 4u);
}

TEST_F(Fixture, OutOfLimitCommandsAreClampedAndSlewedFromTheMeasuredAngle) {
  core.set_active(true);
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 1, 1), 0.0, states, error, safe));
  ASSERT_EQ(core.on_command(1, {3.0, 0.0, 0.0, 0.0}, {}, 0.0, out), CommandResult::kForwarded);
  EXPECT_DOUBLE_EQ(out.modules[0].position, M_PI / 2);  // first command: clamped, not slewed
  EXPECT_EQ(core.counters().clamped_position, 1u);
  // 10 ms of module time (stamps) later, whatever the wall clock says: 3 rad/s x 10 ms.
  ASSERT_EQ(core.on_command(1 + 10000000, {-M_PI / 2, 0.0, 0.0, 0.0}, {}, 0.0001, out), CommandResult::kForwarded);
  EXPECT_NEAR(out.modules[0].position, M_PI / 2 - 3.0 * 0.01, 1e-12);
  EXPECT_EQ(core.counters().slewed, 1u);
}

TEST_F(Fixture, ARepeatedStampKeepsTheSetPointHoweverLongTheWallClockTook) {
  // A paused lockstep simulator repeats the feedback of one step; answers to it must not move
  // the modules by wall time (that made runs depend on how often the world was read).
  core.set_active(true);
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 0, 0), 0.0, states, error, safe));
  ASSERT_EQ(core.on_command(0, {0.5, 0.0, 0.0, 0.0}, {}, 0.0, out), CommandResult::kForwarded);
  EXPECT_DOUBLE_EQ(out.modules[0].position, 0.5);  // first command: not slewed
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 0, 0), 5.0, states, error, safe));
  ASSERT_EQ(core.on_command(0, {-0.5, 0.0, 0.0, 0.0}, {}, 5.0, out), CommandResult::kForwarded);
  EXPECT_DOUBLE_EQ(out.modules[0].position, 0.5);  // stamp 0 again: no module time passed
}

TEST_F(Fixture, ACommandOlderThanTheLastForwardedIsRefusedUnlessModuleTimeRestarted) {
  core.set_active(true);
  const std::vector<double> q = {0.1, 0.0, 0.0, 0.0};
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 1, 1000), 0.0, states, error, safe));
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 2, 2000), 0.005, states, error, safe));
  ASSERT_EQ(core.on_command(2000, q, {}, 0.006, out), CommandResult::kForwarded);
  // The answer to feedback 1 arrives after the answer to feedback 2 (the network reordered them).
  out.modules.clear();
  EXPECT_EQ(core.on_command(1000, q, {}, 0.007, out), CommandResult::kRejectedOutOfOrder);
  EXPECT_TRUE(out.modules.empty());
  EXPECT_EQ(core.counters().rejected_out_of_order, 1u);
  EXPECT_EQ(core.counters().commands_forwarded, 1u);
  // The same answer again is not out of order (a repeated answer keeps the set point).
  EXPECT_EQ(core.on_command(2000, q, {}, 0.008, out), CommandResult::kForwarded);
  // Module time went back (a simulator reset restarts it at 0): an earlier stamp is the new
  // time base, and with no feedback stamp to measure it by, it slews by wall time (3 rad/s x 0.1 s).
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 3, 0), 0.01, states, error, safe));
  ASSERT_EQ(core.on_command(-7, {-0.5, 0.0, 0.0, 0.0}, {}, 0.108, out), CommandResult::kForwarded);
  EXPECT_NEAR(out.modules[0].position, 0.1 - 0.3, 1e-12);
  EXPECT_EQ(core.counters().rejected_out_of_order, 1u);
  // Activation starts the order afresh.
  core.set_active(false);
  core.set_active(true);
  EXPECT_EQ(core.on_command(-9, q, {}, 0.2, out), CommandResult::kForwarded);
}

TEST_F(Fixture, StaleCommandsGetHoldThenFreshCommandsResume) {
  core.set_active(true);
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 1, 1), 0.0, states, error, safe));
  std::string fault;
  EXPECT_FALSE(core.on_tick(0.05, fault).has_value());  // within the 0.1 s lifetime
  auto hold = core.on_tick(0.11, fault);
  ASSERT_TRUE(hold.has_value());
  EXPECT_EQ(hold->modules[0].mode, ModuleMode::kHold);
  EXPECT_EQ(hold->feedback_sequence, 1u);
  EXPECT_EQ(core.status(), "holding: stale commands");
  EXPECT_FALSE(core.on_tick(0.2, fault).has_value());  // once per feedback
  EXPECT_EQ(core.counters().stale_holds, 1u);
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 2, 2), 0.21, states, error, safe));
  ASSERT_EQ(core.on_command(2, {0, 0.01, 0.02, 0.03}, {}, 0.22, out), CommandResult::kForwarded);
  EXPECT_EQ(core.status(), "ok");
}

TEST_F(Fixture, ModuleTimeoutIsAFault) {
  core.reset(0.0);
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 1, 1), 0.1, states, error, safe));
  std::string fault;
  for (double t : {0.1, 0.2, 0.3}) core.on_tick(t, fault);  // the watchdog ticks far more often than the timeout
  EXPECT_TRUE(fault.empty());
  core.on_tick(0.36, fault);  // 0.26 s > 0.25 s timeout
  EXPECT_NE(fault.find("no module feedback for 0.26"), std::string::npos) << fault;
  EXPECT_EQ(core.status().rfind("fault: ", 0), 0u);
}

TEST_F(Fixture, AStalledHalGivesTheModulesAFreshTimeoutBeforeJudgingThem) {
  core.reset(0.0);
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 1, 1), 0.1, states, error, safe));
  std::string fault;
  core.on_tick(0.105, fault);
  core.on_tick(1.2, fault);  // the HAL slept 1.1 s: its own stall, not the modules' silence
  EXPECT_TRUE(fault.empty()) << fault;
  EXPECT_EQ(core.counters().own_stalls, 1u);
  core.on_tick(1.3, fault);
  EXPECT_TRUE(fault.empty());
  core.on_tick(1.46, fault);  // 0.26 s after the stall with no feedback: now it is a fault
  EXPECT_NE(fault.find("no module feedback for 0.26"), std::string::npos) << fault;
}

TEST_F(Fixture, LimpSafeModeAndVelocityFilter) {
  HalParams p;
  p.safe_mode = ModuleMode::kLimp;
  p.velocity_cutoff_hz = 1.0;
  HalCore limp(cal, p);
  auto f = frame_for(cal, 1, 0);
  ASSERT_TRUE(limp.on_feedback(f, 0.0, states, error, safe));
  EXPECT_EQ(safe->modules[3].mode, ModuleMode::kLimp);
  for (auto& m : f.modules) m.velocity = 1.0;
  f.stamp_ns = 10000000;  // 10 ms later
  ASSERT_TRUE(limp.on_feedback(f, 0.01, states, error, safe));
  const double rc = 1.0 / (2.0 * M_PI);
  EXPECT_NEAR(states.velocity[0], 0.01 / (rc + 0.01), 1e-12);  // first-order low-pass step
}

TEST_F(Fixture, RepeatedFeedbackKeepsItsArrivalAndGetsItsAnswerAgain) {
  core.set_active(true);
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 5, 5), 0.0, states, error, safe));
  // The bus repeats sequence 5 every 50 ms: the hold still comes 0.1 s after the first arrival.
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 5, 5), 0.05, states, error, safe));
  EXPECT_FALSE(safe.has_value());
  std::string fault;
  auto hold = core.on_tick(0.101, fault);
  ASSERT_TRUE(hold.has_value());
  EXPECT_EQ(hold->feedback_sequence, 5u);
  // Another repeat after the answer: the answer is sent again (it was probably lost).
  ASSERT_TRUE(core.on_feedback(frame_for(cal, 5, 5), 0.15, states, error, safe));
  ASSERT_TRUE(safe.has_value());
  EXPECT_EQ(safe->feedback_sequence, 5u);
  EXPECT_EQ(safe->modules[0].mode, ModuleMode::kHold);
}

TEST_F(Fixture, TheGyroOffsetsComeFromTheFramesBeforeActivationAndANonFiniteImuIsRefused) {
  HalParams params;
  params.imu_calibration_frames = 2;
  HalCore c{cal, params};
  auto f = frame_for(cal, 1, 1000);
  for (auto& m : f.modules) m.imu.gyro = {0.2, -0.1, 0.05 * m.id};
  ASSERT_TRUE(c.on_feedback(f, 0.0, states, error, safe));
  EXPECT_FALSE(c.imu_calibrated());
  EXPECT_EQ(states.imu[3].gyro[2], 0.05 * cal.modules[3].id);  // raw until the estimate is made
  f.sequence = 2;
  f.stamp_ns = 2000;
  ASSERT_TRUE(c.on_feedback(f, 0.0, states, error, safe));
  ASSERT_TRUE(c.imu_calibrated());
  EXPECT_EQ(states.imu[3].gyro[2], 0.0);
  c.set_active(true, 0.0);
  for (auto& m : f.modules) m.imu.gyro[0] += 1.0;  // turning: the offset stays
  f.sequence = 3;
  f.stamp_ns = 3000;
  ASSERT_TRUE(c.on_feedback(f, 0.0, states, error, safe));
  EXPECT_NEAR(states.imu[0].gyro[0], 1.0, 1e-15);
  f.sequence = 4;
  f.stamp_ns = 4000;
  f.modules[1].imu.accelerometer[1] = std::nan("");
  EXPECT_FALSE(c.on_feedback(f, 0.0, states, error, safe));
  EXPECT_EQ(error, "non-finite feedback from module id " + std::to_string(f.modules[1].id));
  EXPECT_EQ(c.counters().rejected_feedback, 1u);
  c.reset(0.0);  // configure again: a new estimate
  EXPECT_FALSE(c.imu_calibrated());
}

// A bus that marks fields unreported (HEBI's field bits): the HAL reads only what was reported.
TEST(HalCoreReportedFields, EffortFromTheModuleVelocityFromTheAngleAndNothingReadAsZero) {
  RobotCalibration cal = default_calibration(2);
  cal.modules[1].direction = -1.0;
  cal.modules[1].torque_offset = 0.5;
  HalParams params;
  params.velocity_cutoff_hz = 0.0;  // unfiltered: the closed form below
  HalCore core(cal, params);
  JointStates states;
  std::string error;
  std::optional<CommandFrame> safe;
  auto frame = [&](std::uint64_t seq, double angle) {
    FeedbackFrame f;
    f.sequence = seq;
    f.stamp_ns = static_cast<std::int64_t>(seq) * 10'000'000;  // 100 Hz
    for (const auto& m : cal.modules) {
      RawFeedback r;
      r.id = m.id;
      r.output_angle = angle;
      r.effort = 1.25;
      r.spring_deflection = std::nan("");  // not a reading: its bit is clear
      r.velocity = std::nan("");
      r.reported = kFieldOutputAngle | kFieldEffort | kFieldImuGyro;
      f.modules.push_back(r);
    }
    return f;
  };
  ASSERT_TRUE(core.on_feedback(frame(1, 0.10), 0.0, states, error, safe)) << error;
  ASSERT_TRUE(core.on_feedback(frame(2, 0.13), 0.01, states, error, safe)) << error;
  EXPECT_DOUBLE_EQ(states.effort[0], 1.25);                 // the module's own torque, not k * deflection
  EXPECT_DOUBLE_EQ(states.effort[1], -1.0 * (1.25 - 0.5));  // direction and offset as for the spring's
  EXPECT_NEAR(states.velocity[0], 3.0, 1e-9);               // (0.13 - 0.10) / 0.01 s
  EXPECT_NEAR(states.velocity[1], -3.0, 1e-9);
  EXPECT_EQ(states.imu_missing, kFieldImuOrientation | kFieldImuAccelerometer);
  // No angle, or no torque of either kind: refused whole, counted.
  auto no_angle = frame(3, 0.2);
  no_angle.modules[1].reported &= ~kFieldOutputAngle;
  EXPECT_FALSE(core.on_feedback(no_angle, 0.02, states, error, safe));
  EXPECT_EQ(error, "module id 2 reports no output angle");
  auto no_torque = frame(4, 0.2);
  no_torque.modules[0].reported &= ~kFieldEffort;
  EXPECT_FALSE(core.on_feedback(no_torque, 0.03, states, error, safe));
  EXPECT_EQ(error, "module id 1 reports neither its effort nor its spring deflection");
  auto nan_effort = frame(5, 0.2);
  nan_effort.modules[0].effort = std::nan("");
  EXPECT_FALSE(core.on_feedback(nan_effort, 0.04, states, error, safe));
  EXPECT_EQ(error, "non-finite feedback from module id 1");
  EXPECT_EQ(core.counters().rejected_feedback, 3u);
}
