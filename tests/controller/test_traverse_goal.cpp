// One Traverse goal, pure: the heading law, the relative target, and each way a goal ends.
#include <gtest/gtest.h>

#include <cmath>

#include "snake_dc/controller/traverse_goal.hpp"

using namespace snake_dc::controller;

namespace {

PlanarPose at(double t, double x, double y, double heading, double distance = 0.0) {
  return PlanarPose{t, {x, y}, heading, distance};
}

TraverseRequest to(double x, double y, double tolerance = 0.1, double timeout = 0.0) {
  TraverseRequest r;
  r.target = {x, y};
  r.tolerance = tolerance;
  r.timeout = timeout;
  return r;
}

}  // namespace

TEST(TraverseGoal, WrapsAnglesIntoMinusPiToPi) {
  EXPECT_DOUBLE_EQ(wrap_angle(0.5), 0.5);
  EXPECT_NEAR(wrap_angle(2 * M_PI + 0.25), 0.25, 1e-12);
  EXPECT_NEAR(wrap_angle(-2 * M_PI - 0.25), -0.25, 1e-12);
  EXPECT_DOUBLE_EQ(wrap_angle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrap_angle(-M_PI), M_PI) << "(-pi, pi]";
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-12);
}

// angular.z = max_angular * clamp(error / heading_band, -1, 1), linear.x = speed * max_linear.
TEST(TraverseGoal, SteersProportionallyInsideTheBandAndFullyBeyondIt) {
  TraverseParams params;
  params.heading_band = 0.5;
  params.speed = 0.8;
  TeleopParams teleop;
  teleop.max_linear = 0.05;
  teleop.max_angular = 0.4;
  struct Case {
    double heading, expected_error;
  };
  // Target straight ahead along +x of odom at (1, 0): the error is -heading.
  for (const Case c :
       {Case{0.0, 0.0}, Case{0.25, -0.25}, Case{-0.1, 0.1}, Case{1.0, -1.0}, Case{-2.0, 2.0}, Case{3.0, -3.0}}) {
    TraverseGoal goal(to(1.0, 0.0), params, teleop, at(0, 0, 0, c.heading));
    const auto s = goal.update(at(0.1, 0, 0, c.heading));
    EXPECT_NEAR(s.heading_error, c.expected_error, 1e-12) << c.heading;
    EXPECT_NEAR(s.command.linear_x, 0.04, 1e-12);
    EXPECT_NEAR(s.command.angular_z, 0.4 * std::clamp(c.expected_error / 0.5, -1.0, 1.0), 1e-12) << c.heading;
    EXPECT_EQ(s.outcome, TraverseOutcome::kRunning);
  }
  // A target to the left (counter-clockwise) asks a positive angular.z (REP 103).
  TraverseGoal left(to(0.0, 1.0), params, teleop, at(0, 0, 0, 0.0));
  EXPECT_NEAR(left.update(at(0.1, 0, 0, 0.0)).command.angular_z, 0.4, 1e-12);
}

TEST(TraverseGoal, PlacesARelativeTargetInBaseLinkAtTheStart) {
  TraverseRequest r = to(1.0, 0.5);
  r.relative = true;
  TraverseGoal goal(r, {}, {}, at(0, 2.0, 3.0, M_PI / 2));  // facing +y of odom
  EXPECT_NEAR(goal.target().x(), 2.0 - 0.5, 1e-12) << "base_link's +y (left) is odom's -x here";
  EXPECT_NEAR(goal.target().y(), 3.0 + 1.0, 1e-12);
  EXPECT_NEAR(goal.start_distance(), std::hypot(1.0, 0.5), 1e-12);
}

TEST(TraverseGoal, IsReachedWithinTheToleranceAndReportsProgress) {
  TraverseGoal goal(to(1.0, 0.0, 0.1), {}, {}, at(10.0, 0, 0, 0, 5.0));
  auto s = goal.update(at(12.0, 0.5, 0.0, 0.0, 5.6));
  EXPECT_EQ(s.outcome, TraverseOutcome::kRunning);
  EXPECT_NEAR(s.distance_remaining, 0.5, 1e-12);
  EXPECT_NEAR(s.progress, 0.5, 1e-12);
  EXPECT_NEAR(s.distance_travelled, 0.6, 1e-12);
  EXPECT_NEAR(s.elapsed, 2.0, 1e-12);
  s = goal.update(at(13.0, 0.91, 0.0, 0.0, 6.1));
  EXPECT_EQ(s.outcome, TraverseOutcome::kReached);
  EXPECT_EQ(s.command.linear_x, 0.0) << "an ended goal asks nothing";
  EXPECT_EQ(goal.update(at(14.0, 0.0, 0.0, 0.0)).outcome, TraverseOutcome::kReached) << "ended stays ended";
}

TEST(TraverseGoal, TimesOutAfterTheTimeout) {
  TraverseGoal goal(to(5.0, 0.0, 0.1, 3.0), {}, {}, at(1.0, 0, 0, 0));
  double x = 0;
  TraverseGoal::Step s;
  for (double t = 1.0; t <= 4.0 + 1e-9; t += 0.5) s = goal.update(at(t, x += 0.1, 0, 0));
  EXPECT_EQ(s.outcome, TraverseOutcome::kRunning) << "elapsed 3.0 s is not beyond 3.0 s";
  EXPECT_EQ(goal.update(at(4.01, x, 0, 0)).outcome, TraverseOutcome::kTimedOut);
}

// Jammed: moved less than jam_distance over a full jam_window; ends after jam_abort s of it.
TEST(TraverseGoal, EndsJammedAfterJamAbortSecondsWithoutProgress) {
  TraverseParams params;
  params.jam_window = 2.0;
  params.jam_distance = 0.02;
  params.jam_abort = 3.0;
  TraverseGoal goal(to(5.0, 0.0), params, {}, at(0, 0, 0, 0));
  TraverseGoal::Step s;
  // Moving 0.05 m/s: never jammed.
  for (int k = 1; k <= 40; ++k) s = goal.update(at(0.1 * k, 0.005 * k, 0, 0));
  EXPECT_FALSE(s.jammed);
  // Stopped at x = 0.2 from t = 4: jammed once the last 2 s moved < 0.02 m, ends 3 s later.
  double first_jam = -1, ended = -1;
  for (int k = 41; k <= 120 && ended < 0; ++k) {
    s = goal.update(at(0.1 * k, 0.2, 0, 0));
    if (s.jammed && first_jam < 0) first_jam = 0.1 * k;
    if (s.outcome == TraverseOutcome::kJammed) ended = 0.1 * k;
  }
  EXPECT_NEAR(first_jam, 5.7, 0.06) << "0.2 - x(t - 2 s) < 0.02 m once t - 2 s > 3.6 s";
  EXPECT_NEAR(ended, first_jam + 3.0, 0.11);
  EXPECT_NEAR(s.jammed_time, 3.0, 0.11);
}

// The progress rule (nav2's progress checker): a body that moves but gets no closer (circling at
// 1 m from the target, 0.1 m/s: the displacement jam rule never fires) ends jammed
// progress_window after its last progress_distance of gain; slow but steady gain never does.
TEST(TraverseGoal, EndsJammedWhenItGainsNothingTowardTheTargetForTheProgressWindow) {
  TraverseParams params;
  params.jam_abort = 0.0;  // the displacement rule off: only the progress rule can end it
  params.progress_window = 20.0;
  params.progress_distance = 0.05;
  // The target at the origin; the body starts 1.5 m away, is at 1.0 m at t = 2 s (progress: the
  // new baseline), then circles at 1.0 m.
  TraverseGoal goal(to(0.0, 0.0), params, {}, at(0, 1.5, 0, M_PI));
  TraverseGoal::Step s;
  for (int k = 1; k < 20; ++k) s = goal.update(at(0.1 * k, 1.5, 0, M_PI));
  s = goal.update(at(2.0, 1.0, 0, M_PI));
  double ended = -1;
  for (int k = 21; k <= 400 && ended < 0; ++k) {
    const double t = 0.1 * k, a = 0.1 * (t - 2.0);  // 0.1 m/s on the 1 m circle
    s = goal.update(at(t, std::cos(a), std::sin(a), a + M_PI / 2));
    EXPECT_FALSE(s.jammed) << "it moves: the displacement rule does not see it";
    if (s.outcome == TraverseOutcome::kJammed) ended = t;
  }
  EXPECT_NEAR(ended, 22.0, 0.01) << "20 s after the last gain";
  EXPECT_TRUE(s.no_progress);
  // Steady gain of 0.05 m every 15 s: never.
  TraverseGoal slow(to(0.0, 0.0), params, {}, at(0, 1.2, 0, M_PI));
  for (int k = 1; k <= 600; ++k) {
    s = slow.update(at(0.1 * k, 1.2 - 0.05 / 15.0 * 0.1 * k, 0, M_PI));
    ASSERT_EQ(s.outcome, TraverseOutcome::kRunning) << 0.1 * k;
  }
  // Off (0): circling forever is not jammed.
  params.progress_window = 0.0;
  TraverseGoal off(to(0.0, 0.0), params, {}, at(0, 1.0, 0, M_PI / 2));
  for (int k = 1; k <= 600; ++k) {
    const double a = 0.01 * k;
    ASSERT_EQ(off.update(at(0.1 * k, std::cos(a), std::sin(a), a + M_PI / 2)).outcome, TraverseOutcome::kRunning);
  }
}

TEST(TraverseGoal, NamesWhatIsWrongWithARequest) {
  EXPECT_EQ(traverse_request_error(to(1, 0)), "");
  EXPECT_EQ(traverse_request_error(to(NAN, 0)), "target is not finite");
  EXPECT_EQ(traverse_request_error(to(1, 0, 0.0)), "tolerance must be a finite number > 0 m");
  EXPECT_EQ(traverse_request_error(to(1, 0, 0.1, -1.0)), "timeout must be a finite number >= 0 s (0: none)");
  EXPECT_EQ(traverse_request_error(to(1, 0, 0.1, INFINITY)), "timeout must be a finite number >= 0 s (0: none)");
}
