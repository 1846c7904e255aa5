// Teleop: the command's closed-form mapping onto the gait, the ramps, the deadman, motion changes
// through a straight standstill, and refused commands.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "snake_dc/controller/teleop.hpp"

using namespace snake_dc::controller;

namespace {

const NamedGait kForward{"paper", "", {0.6, 6.28, 1.5, 0.0, 0.0}, {0.0, 6.28, 1.5, 0.0, 0.0}};
const NamedGait kSide{"sidewinding", "", {0.6, 7.5, 3.0, 0.0, 0.785}, {0.6, 7.5, 3.0, 0.0, 0.0}};
const NamedGait kTurn{"differential_turning", "", {0.08, 7.85, 2.0, 0.0, -1.57}, {0.3, 7.85, 2.0, 0.0, 0.0}};

TeleopParams params() {
  TeleopParams p;  // max_linear 0.05, max_angular 0.5, max_offset 0.3, timeout 0.5, ramp 1
  return p;
}

/// Updates every 5 ms from t0 for `seconds`, re-sending `c` every 0.1 s when `resend`.
Teleop::Output run(Teleop& t, double& time, double seconds, const TeleopCommand* resend = nullptr) {
  Teleop::Output out;
  for (double end = time + seconds; time < end - 1e-12; time += 0.005) {
    if (resend && std::fmod(time + 1e-9, 0.1) < 0.005) {
      EXPECT_EQ(t.command(time, *resend), "");
    }
    out = t.update(time, 0.005);
  }
  return out;
}

}  // namespace

TEST(Teleop, LinearXScalesTheForwardGaitAndAngularZSteersIt) {
  Teleop t(params(), kForward, kSide, kTurn);
  double time = 0;
  const TeleopCommand half{0.025, 0.0, 0.25};
  const auto out = run(t, time, 2.0, &half);  // past the 1 s ramp
  EXPECT_EQ(out.motion, TeleopMotion::kForward);
  EXPECT_DOUBLE_EQ(out.lateral.temporal_frequency, 1.5 * 0.5);
  EXPECT_DOUBLE_EQ(out.lateral.amplitude, 0.6);
  EXPECT_DOUBLE_EQ(out.lateral.offset, -0.3 * 0.5);  // a positive offset turns clockwise
  EXPECT_DOUBLE_EQ(out.lateral.spatial_frequency, 6.28);
  // Reversing: the wave runs the other way and the offset flips, so angular.z keeps its sense.
  const TeleopCommand back{-0.05, 0.0, 0.25};
  const auto rev = run(t, time, 3.0, &back);
  EXPECT_DOUBLE_EQ(rev.lateral.temporal_frequency, -1.5);
  EXPECT_DOUBLE_EQ(rev.lateral.offset, 0.15);
}

TEST(Teleop, RampsUpAtTheRampTimeAndTheDeadmanStraightensTheBody) {
  Teleop t(params(), kForward, kSide, kTurn);
  double time = 0;
  ASSERT_EQ(t.command(time, {0.05, 0.0, 0.0}), "");
  auto out = run(t, time, 0.25);
  EXPECT_NEAR(t.speed_fraction(), 0.25, 1e-9);
  EXPECT_NEAR(out.lateral.amplitude, 0.6 * 0.25, 1e-9);
  out = run(t, time, 0.25);  // t = 0.5: still within the timeout
  EXPECT_NEAR(t.speed_fraction(), 0.5, 1e-9);
  EXPECT_FALSE(t.timed_out(time - 0.005));
  out = run(t, time, 2.0);  // no command since t = 0: stopped by the deadman, straight
  EXPECT_TRUE(t.timed_out(time));
  EXPECT_EQ(out.motion, TeleopMotion::kStopped);
  EXPECT_EQ(out.lateral.amplitude, 0.0);
  EXPECT_EQ(out.lateral.temporal_frequency, 0.0);
  EXPECT_EQ(out.lateral.offset, 0.0);
}

TEST(Teleop, AChangeOfMotionPassesThroughAStraightStandstill) {
  Teleop t(params(), kForward, kSide, kTurn);
  double time = 0;
  const TeleopCommand ahead{0.05, 0.0, 0.0}, side{0.0, 0.05, 0.0};
  run(t, time, 1.5, &ahead);
  ASSERT_EQ(t.motion(), TeleopMotion::kForward);
  ASSERT_EQ(t.command(time, side), "");
  bool straight_before_switch = false;
  for (int k = 0; k < 600 && t.motion() != TeleopMotion::kSidewind; ++k) {
    const double engage = t.amplitude_fraction();
    t.command(time, side);
    t.update(time, 0.005);
    if (t.motion() == TeleopMotion::kSidewind) straight_before_switch = engage == 0.0;
    time += 0.005;
  }
  EXPECT_TRUE(straight_before_switch);
  const auto out = run(t, time, 1.5, &side);
  EXPECT_EQ(out.motion, TeleopMotion::kSidewind);
  EXPECT_DOUBLE_EQ(out.dorsal.amplitude, 0.6);
  EXPECT_DOUBLE_EQ(out.lateral.temporal_frequency, 3.0);
  EXPECT_DOUBLE_EQ(out.lateral.phase, 0.785);
  // Turn in place: angular.z alone, its sign the gait's direction.
  const TeleopCommand spin{0.0, 0.0, -0.5};
  const auto turn = run(t, time, 4.0, &spin);
  EXPECT_EQ(turn.motion, TeleopMotion::kTurnInPlace);
  EXPECT_DOUBLE_EQ(turn.dorsal.temporal_frequency, -2.0);
}

// Beyond a limit: clamped to it, each component on its own, either sign (teleop_twist_keyboard's
// defaults: 0.5 m/s and 1 rad/s against max_linear 0.05, max_angular 0.5); within: as asked.
TEST(Teleop, ClampsEachComponentBeyondItsLimitAndTakesIt) {
  struct Case {
    TeleopCommand asked;
    double speed_fraction;  // the forward motion's signed share of the gait's frequency once ramped
    double offset_sign;     // a positive angular.z turns counter-clockwise: a negative offset forward
  };
  for (const auto& c :
       {Case{{0.5, 0, 1.0}, 1.0, -1.0}, Case{{-0.5, 0, -1.0}, -1.0, -1.0}, Case{{0.051, 0, 0}, 1.0, 0.0}}) {
    Teleop t(params(), kForward, kSide, kTurn);
    ASSERT_EQ(t.command(0.0, c.asked), "") << c.asked.linear_x;
    EXPECT_TRUE(t.clamped());
    Teleop within(params(), kForward, kSide, kTurn);
    ASSERT_EQ(
        within.command(0.0, {std::clamp(c.asked.linear_x, -0.05, 0.05), 0, std::clamp(c.asked.angular_z, -0.5, 0.5)}),
        "");
    EXPECT_FALSE(within.clamped());
    for (int k = 1; k <= 40; ++k) {  // 2 s: past the 1 s ramps; a command every 0.05 s
      const double time = 0.05 * k;
      ASSERT_EQ(t.command(time, c.asked), "");
      ASSERT_EQ(within.command(
                    time, {std::clamp(c.asked.linear_x, -0.05, 0.05), 0, std::clamp(c.asked.angular_z, -0.5, 0.5)}),
                "");
      const auto a = t.update(time, 0.05), b = within.update(time, 0.05);
      EXPECT_EQ(a.lateral, b.lateral) << "the clamped command runs as the limit itself, t = " << time;
    }
    EXPECT_EQ(t.speed_fraction(), c.speed_fraction);
    EXPECT_EQ(t.offset() > 0 ? 1.0 : t.offset() < 0 ? -1.0 : 0.0, c.offset_sign);
  }
  Teleop side(params(), kForward, kSide, kTurn);
  Teleop::Output out;
  for (int k = 0; k <= 60; ++k) {
    ASSERT_EQ(side.command(0.05 * k, {0, -0.06, 0}), "");
    EXPECT_TRUE(side.clamped());
    out = side.update(0.05 * k, 0.05);
  }
  EXPECT_EQ(out.motion, TeleopMotion::kSidewind);
  EXPECT_EQ(side.speed_fraction(), -1.0) << "-0.06 m/s sideways runs as -max_linear";
}

TEST(Teleop, RefusesBadCommandsAndKeepsTheLastGoodOne) {
  Teleop t(params(), kForward, kSide, kTurn);
  EXPECT_EQ(t.command(0.0, {std::numeric_limits<double>::quiet_NaN(), 0, 0}), "a non-finite velocity");
  EXPECT_EQ(t.command(0.0, {0, 0, std::numeric_limits<double>::infinity()}), "a non-finite velocity");
  ASSERT_EQ(t.command(0.0, {0.05, 0, 0}), "");
  EXPECT_FALSE(t.clamped());
  EXPECT_EQ(t.command(0.3, {std::numeric_limits<double>::quiet_NaN(), 0, 0}), "a non-finite velocity");
  EXPECT_TRUE(t.timed_out(0.51));  // the refused command did not feed the deadman
  Teleop planar(params(), kForward, std::nullopt, std::nullopt);
  EXPECT_EQ(planar.command(0.0, {0, 0.01, 0}),
            "sidewinding needs the dorsal plane (planar: false) and a sidewinding gait");
  EXPECT_EQ(planar.command(0.0, {0, 0, 0.1}),
            "turning in place needs the dorsal plane (planar: false) and a turn-in-place gait");
  EXPECT_EQ(planar.command(0.0, {0.01, 0, 0.1}), "");  // steering while moving needs no dorsal plane
}

TEST(Teleop, AJoystickDrivesOnlyWhileItsEnableButtonIsHeld) {
  const JoyMapping m;  // enable 4, linear_x axis 1, linear_y axis 2, angular_z axis 0
  const TeleopParams limits = params();
  const float axes[4] = {0.5f, 1.0f, -0.25f, 0.9f};
  std::int32_t buttons[6] = {0, 0, 0, 0, 1, 0};
  const auto c = joy_command(m, limits, axes, 4, buttons, 6);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->linear_x, 0.05);
  EXPECT_DOUBLE_EQ(c->angular_z, 0.25);
  EXPECT_DOUBLE_EQ(c->linear_y, -0.0125);
  buttons[4] = 0;
  EXPECT_FALSE(joy_command(m, limits, axes, 4, buttons, 6));  // released: nothing feeds the deadman
  EXPECT_FALSE(joy_command(m, limits, axes, 4, buttons, 4));  // no such button in the message
  buttons[4] = 1;
  JoyMapping scaled = m;
  scaled.scale_linear_x = 3.0;  // clamped to the limit, never beyond: the teleop would refuse it
  EXPECT_DOUBLE_EQ(joy_command(scaled, limits, axes, 4, buttons, 6)->linear_x, 0.05);
  const float nan_axes[2] = {0.0f, std::numeric_limits<float>::quiet_NaN()};
  const auto bad = joy_command(m, limits, nan_axes, 2, buttons, 6);
  ASSERT_TRUE(bad);
  Teleop t(limits, kForward, kSide, kTurn);
  EXPECT_EQ(t.command(0.0, *bad), "a non-finite velocity");                   // refused downstream, as a Twist's NaN
  EXPECT_EQ(joy_command(m, limits, nan_axes, 2, buttons, 6)->linear_y, 0.0);  // axis 2 absent: unused
}
