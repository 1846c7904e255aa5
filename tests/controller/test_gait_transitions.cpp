// Gait changes blend in: after set_gait no set point moves more than transition_rate * dt in a
// step, the set points reach the new gait's and then pass unchanged; with the limit effectively
// off (a naive switch) the same change jumps.
#include <gtest/gtest.h>

#include <cmath>

#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/controller/gait_library.hpp"

using namespace snake_dc::controller;

namespace {

constexpr double kDt = 0.005;

struct Transition {
  double largest_step = 0;  ///< largest |set point change| in one step after the switch, rad
  double settled_at = -1;   ///< s after the switch when in_transition() turned false
};

/// Runs the paper's gait for 1.3 s (a bent shape), switches to `next`, runs 4 s more.
Transition switch_gait(double transition_rate, const GaitParams& next) {
  ControllerParams p;
  p.strategy = Strategy::kNominal;
  p.transition_rate = transition_rate;
  DirectionalComplianceController c(p);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(p.module_count);
  double t = 0;
  for (; t < 1.3; t += kDt) EXPECT_EQ(c.step(t, zero, zero), StepStatus::kOk);
  EXPECT_FALSE(c.in_transition());
  EXPECT_TRUE(c.set_gait(Plane::kLateral, next).empty());
  EXPECT_TRUE(c.in_transition());
  Transition run;
  Eigen::VectorXd last = c.setpoints();
  for (double since = 0; since < 4.0; since += kDt, t += kDt) {
    EXPECT_EQ(c.step(t, zero, zero), StepStatus::kOk);
    run.largest_step = std::max(run.largest_step, (c.setpoints() - last).cwiseAbs().maxCoeff());
    last = c.setpoints();
    if (run.settled_at < 0 && !c.in_transition()) run.settled_at = since;
  }
  return run;
}

}  // namespace

TEST(GaitTransitions, NoSetPointOutrunsTheMotorsAndTheNewGaitIsReached) {
  // Two waves per body, more amplitude, a steering offset: a different shape everywhere.
  const GaitParams next{0.9, 4.0 * M_PI, 1.0, 0.3, 0.0};
  const Transition limited = switch_gait(2.2089, next);
  EXPECT_LE(limited.largest_step, 2.2089 * kDt + 1e-12);
  ASSERT_GE(limited.settled_at, 0.0) << "never caught up with the new gait";
  EXPECT_LT(limited.settled_at, 2.0);  // bounded: the largest gap (~1.5 rad) over the spare speed
  // The same switch unlimited (a naive switch) jumps by far more than the motors could follow.
  const Transition naive = switch_gait(1e6, next);
  EXPECT_GT(naive.largest_step, 0.3);
  EXPECT_EQ(naive.settled_at, kDt * 0);  // caught up at once: nothing blended
}

TEST(GaitTransitions, OutsideATransitionTheSetPointsAreTheGaitsExactly) {
  ControllerParams p;
  p.strategy = Strategy::kNominal;
  DirectionalComplianceController limited(p);
  p.transition_rate = 1e6;
  DirectionalComplianceController free(p);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(p.module_count);
  for (double t = 0; t < 3.0; t += kDt) {
    ASSERT_EQ(limited.step(t, zero, zero), StepStatus::kOk);
    ASSERT_EQ(free.step(t, zero, zero), StepStatus::kOk);
    for (int i = 0; i < p.module_count; ++i) ASSERT_EQ(limited.setpoints()[i], free.setpoints()[i]);
  }
}

TEST(GaitLibrary, RunnableChecksThePlaneAndTheMotorLimit) {
  ControllerParams p;  // planar, transition_rate 2.2089
  NamedGait side{"sidewinding", "", {0.6, 7.5, 3.0, 0, 0.78}, {0.6, 7.5, 3.0, 0, 0}};
  EXPECT_EQ(why_not_runnable(side, p), "gait 'sidewinding' bends the dorsal plane: it needs planar: false");
  p.planar = false;
  EXPECT_EQ(why_not_runnable(side, p), "");
  side.lateral.temporal_frequency = 5.0;
  EXPECT_EQ(why_not_runnable(side, p),
            "gait 'sidewinding' asks 3 rad/s of the joints, beyond transition_rate = 2.209 rad/s");
  const ControllerParams with = with_gait(p, side);
  EXPECT_EQ(with.lateral.gait.temporal_frequency, 5.0);
  EXPECT_EQ(with.dorsal.gait.amplitude, 0.6);
  p.planar = true;
  EXPECT_EQ(with_gait(p, side).dorsal.gait.amplitude, p.dorsal.gait.amplitude);  // planar: dorsal untouched
  EXPECT_TRUE(runs(with, side));
  ControllerParams other = with;
  other.lateral.gait.amplitude = 0.5;  // one field changed: another gait
  EXPECT_FALSE(runs(other, side));
  other = with;
  other.dorsal.gait.phase = 0.1;
  EXPECT_FALSE(runs(other, side));
  other.planar = true;  // a planar controller does not run the dorsal plane: it is not compared
  EXPECT_TRUE(runs(other, side));
  const GaitLibrary library({side, NamedGait{"roll", "", {}, {}}});
  EXPECT_EQ(library.names(), "sidewinding, roll");
  EXPECT_EQ(library.find("roll")->name, "roll");
  EXPECT_EQ(library.find("nope"), nullptr);
}
