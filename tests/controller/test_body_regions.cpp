// The "region" absition frame: absition, friction offset and mode per body region (paper Figs. 2
// and 5 name windows by body region), applied to the windows on each region.
#include <gtest/gtest.h>

#include <cmath>

#include "snake_dc/controller/body_regions.hpp"
#include "snake_dc/controller/directional_compliance_controller.hpp"

using namespace snake_dc::controller;
using Eigen::VectorXd;

namespace {

constexpr double kPhase = M_PI - 2.0 * M_PI * 7.0 / 15.0;  // node 1 at s = 7/15
constexpr double kLeak = 2e-3;                             // relative, see below

// Two regions of half a body; standing windows (omega 0, eta 2 pi) with sharp edges (slope 200)
// and a phase that puts the wave nodes at s = 7/15 and 29/30, midway between lateral joints
// (s = 0, 2/15, ..., 14/15): one window covers the tail half's joints, and a joint 1/30 from a node
// leaks exp(-200/30) = 1.3e-3 of its weight to the neighbour window (the tolerances below).
ControllerParams standing_halves(Strategy strategy) {
  ControllerParams p;
  p.strategy = strategy;
  p.absition_frame = AbsitionFrame::kRegion;
  p.region_count = 2;
  p.window_slope = 200.0;
  p.lateral.gait.temporal_frequency = 0.0;
  p.lateral.gait.phase = kPhase;
  return p;
}

double sin_psi(double s) { return std::sin(2.0 * M_PI * s + kPhase); }  // omega = 0: t-independent

// tau_i = T sin(psi_i) on the lateral joints of the tail half (s >= 0.5), zero elsewhere.
VectorXd tail_torque(const ControllerParams& p, double T) {
  VectorXd tau = VectorXd::Zero(p.module_count);
  for (int i = 0; i < p.module_count; i += 2) {
    const double s = static_cast<double>(i) / (p.module_count - 1);
    if (s >= 0.5) tau[i] = T * sin_psi(s);
  }
  return tau;
}

// Steady state of the tail window: F = T sum_i sin^2 psi_i over its joints, A - A0 = F / K.
double tail_deviation(const ControllerParams& p, double T) {
  double sum = 0.0;
  for (int i = 0; i < p.module_count; i += 2) {
    const double s = static_cast<double>(i) / (p.module_count - 1);
    if (s >= 0.5) sum += sin_psi(s) * sin_psi(s);
  }
  return T * sum / p.lateral.stiffness;
}

void run_for(DirectionalComplianceController& c, double& t, double seconds, const VectorXd& tau) {
  const VectorXd q = VectorXd::Zero(c.params().module_count);
  const int steps = static_cast<int>(std::lround(seconds / c.params().control_period));
  for (int k = 0; k < steps; ++k) {
    t += c.params().control_period;
    ASSERT_EQ(c.step(t, q, tau), StepStatus::kOk);
  }
}

}  // namespace

TEST(BodyRegions, RegionOfSplitsTheBodyIntoEqualLengthsFromTheHead) {
  EXPECT_EQ(region_of(0.0, 3), 0);
  EXPECT_EQ(region_of(0.3333, 3), 0);
  EXPECT_EQ(region_of(1.0 / 3.0, 3), 1);  // a boundary belongs to the tail-side region
  EXPECT_EQ(region_of(10.0 / 15.0, 3), 2);
  EXPECT_EQ(region_of(1.0, 3), 2);
  EXPECT_EQ(region_of(-0.1, 3), 0);
  EXPECT_EQ(region_of(1.1, 3), 2);
  EXPECT_EQ(region_of(0.7, 1), 0);
}

TEST(BodyRegions, TorqueHeldOnOneRegionRaisesItsAbsitionLinearlyAndNoOther) {
  const ControllerParams p = standing_halves(Strategy::kNominal);
  DirectionalComplianceController c(p);
  const VectorXd tau = tail_torque(p, 1.0);
  const double d = tail_deviation(p, 1.0);
  double t = 0.0;
  run_for(c, t, 10.0, tau);  // the admittance settles within ~3 s (time constant ~0.5 s)
  const double a10 = c.region(Plane::kLateral, 1).absition;
  EXPECT_NEAR(c.region(Plane::kLateral, 1).deviation, d, kLeak * d);
  const double rate = c.region(Plane::kLateral, 1).deviation;
  run_for(c, t, 10.0, tau);
  EXPECT_NEAR(c.region(Plane::kLateral, 1).absition - a10, 10.0 * rate, 1e-9);  // linear: settled
  EXPECT_NEAR(c.region(Plane::kLateral, 0).absition, 0.0, 1e-5 * 20.0 * d);
  EXPECT_NEAR(c.region(Plane::kLateral, 0).deviation, 0.0, 1e-5 * d);
  // The window on each half shows its region's absition (the state is the region's).
  int shown = 0;
  for (const Window& w : c.windows(Plane::kLateral)) {
    const double centre = 0.5 * (w.s_left + w.s_right);
    if (centre > 0.5 && centre < 1.0) {
      EXPECT_EQ(w.absition, c.region(Plane::kLateral, 1).absition);
      ++shown;
    }
    if (centre > 0.0 && centre < 0.5) {
      EXPECT_EQ(w.absition, c.region(Plane::kLateral, 0).absition);
      ++shown;
    }
  }
  EXPECT_EQ(shown, 2);
}

TEST(BodyRegions, DynamicalSystemSwitchesOnlyTheWindowsOfTheObstructedRegion) {
  const ControllerParams p = standing_halves(Strategy::kDynamicalSystem);
  DirectionalComplianceController c(p);
  const double d = tail_deviation(p, 1.0);
  const double upper = threshold_upper(p.lateral);
  double t = 0.0;
  // The absition reaches 2 A0 = 1.26 rad·s after about upper / d + the settling lag.
  run_for(c, t, upper / d + 2.0, tail_torque(p, 1.0));
  EXPECT_EQ(c.region(Plane::kLateral, 1).mode, ComplianceMode::kNegative);
  EXPECT_EQ(c.region(Plane::kLateral, 0).mode, ComplianceMode::kNominal);
  int negative = 0, nominal = 0;
  for (const Window& w : c.windows(Plane::kLateral)) {
    const double centre = 0.5 * (w.s_left + w.s_right);
    if (centre > 0.5 && centre < 1.0) negative += w.mode == ComplianceMode::kNegative;
    if (centre > 0.0 && centre < 0.5) nominal += w.mode == ComplianceMode::kNominal;
  }
  EXPECT_EQ(negative, 1);
  EXPECT_EQ(nominal, 1);
  // Released: NDC lets the amplitude fall back to A0, so the absition returns to zero and the
  // region to NC (exit rule "zero").
  run_for(c, t, 60.0, VectorXd::Zero(p.module_count));
  EXPECT_EQ(c.region(Plane::kLateral, 1).mode, ComplianceMode::kNegative)
      << "NDC holds while the absition stays above 0";
  EXPECT_GT(c.region(Plane::kLateral, 1).absition, 0.0);
}

TEST(BodyRegions, ThresholdExitReturnsToNominalOnceBackInsideTheBand) {
  ControllerParams p = standing_halves(Strategy::kDynamicalSystem);
  p.exit_rule = ExitRule::kThreshold;
  p.lateral.threshold_upper = 0.5;
  p.lateral.threshold_lower = -0.5;
  DirectionalComplianceController c(p);
  double t = 0.0;
  run_for(c, t, 0.5 / tail_deviation(p, 1.0) + 2.0, tail_torque(p, 1.0));
  ASSERT_EQ(c.region(Plane::kLateral, 1).mode, ComplianceMode::kNegative);
  // A pull the other way lowers the absition; under "threshold" NC returns at 0.5, not at 0.
  const VectorXd pull = tail_torque(p, -1.0);
  while (c.region(Plane::kLateral, 1).absition > 0.5 && t < 200.0) run_for(c, t, p.control_period, pull);
  run_for(c, t, p.control_period, pull);
  EXPECT_EQ(c.region(Plane::kLateral, 1).mode, ComplianceMode::kNominal);
  EXPECT_GT(c.region(Plane::kLateral, 1).absition, 0.4);
}

TEST(BodyRegions, CalibrationMeasuresEachRegionsOffsetAndThenCancelsIt) {
  const ControllerParams p = standing_halves(Strategy::kNominal);
  DirectionalComplianceController c(p);
  const VectorXd tau = tail_torque(p, 1.0);
  double t = 0.0;
  run_for(c, t, 5.0, tau);  // settle, then measure the steady offset
  c.begin_friction_calibration();
  run_for(c, t, 10.0, tau);
  ASSERT_TRUE(c.end_friction_calibration());
  const double d = tail_deviation(p, 1.0);
  EXPECT_NEAR(c.region(Plane::kLateral, 1).friction_offset, d, kLeak * d);
  EXPECT_NEAR(c.region(Plane::kLateral, 0).friction_offset, 0.0, 1e-5 * d);
  run_for(c, t, 20.0, tau);
  EXPECT_NEAR(c.region(Plane::kLateral, 1).absition, 0.0, 1e-6);  // the same torque: cancelled
  // set_friction_offset sets the plane's and, as a default, every region's.
  c.set_friction_offset(Plane::kLateral, 0.25);
  EXPECT_DOUBLE_EQ(c.friction_offset(Plane::kLateral), 0.25);
  EXPECT_DOUBLE_EQ(c.region(Plane::kLateral, 0).friction_offset, 0.25);
  EXPECT_DOUBLE_EQ(c.region(Plane::kLateral, 1).friction_offset, 0.25);
}

TEST(BodyRegions, WindowFrameKeepsModesPerWindow) {
  // The same obstruction in the window frame: standing windows keep their own absition, so the
  // tail window's absition equals the region's (same joints), and the head window's stays 0.
  ControllerParams p = standing_halves(Strategy::kNominal);
  p.absition_frame = AbsitionFrame::kWindow;
  DirectionalComplianceController c(p);
  double t = 0.0;
  run_for(c, t, 20.0, tail_torque(p, 1.0));
  for (const Window& w : c.windows(Plane::kLateral)) {
    const double centre = 0.5 * (w.s_left + w.s_right);
    if (centre > 0.0 && centre < 0.5) {
      EXPECT_NEAR(w.absition, 0.0, 1e-4);
    }
    if (centre > 0.5 && centre < 1.0) {
      EXPECT_NEAR(w.absition, c.region(Plane::kLateral, 1).absition, kLeak * c.region(Plane::kLateral, 1).absition);
    }
  }
}

TEST(BodyRegions, CalibrationRunsInTheStrategysRestingMode) {
  // A torque that squeezes the tail half: under ds the calibration runs NC (the amplitude yields,
  // the offset is negative); under ds_pdc it runs PDC (the amplitude cannot fall below A0: offset 0).
  for (const Strategy strategy : {Strategy::kDynamicalSystem, Strategy::kDynamicalSystemPdc}) {
    const ControllerParams p = standing_halves(strategy);
    DirectionalComplianceController c(p);
    double t = 0.0;
    c.begin_friction_calibration();
    run_for(c, t, 10.0, tail_torque(p, -1.0));
    ASSERT_TRUE(c.end_friction_calibration());
    const double offset = c.region(Plane::kLateral, 1).friction_offset;
    if (strategy == Strategy::kDynamicalSystem) {
      EXPECT_LT(offset, -0.3 * tail_deviation(p, 1.0));
    } else {
      EXPECT_NEAR(offset, 0.0, 1e-12);
      EXPECT_EQ(c.region(Plane::kLateral, 1).mode, ComplianceMode::kPositive);
    }
  }
}

TEST(BodyRegions, MeasuredSourceFitsTheAmplitudeTheJointsReached) {
  // Joints held on a serpenoid of amplitude A0 + d (the body forced off its shape while A_d stays
  // at A0, no torque): "measured" sees d in every region, "desired" sees nothing.
  for (const AbsitionSource source : {AbsitionSource::kMeasured, AbsitionSource::kDesired}) {
    ControllerParams p = standing_halves(Strategy::kNominal);
    p.absition_source = source;
    DirectionalComplianceController c(p);
    const double a0 = p.lateral.gait.amplitude, d = -0.2;
    VectorXd q = VectorXd::Zero(p.module_count);
    for (int i = 0; i < p.module_count; i += 2)
      q[i] = (a0 + d) * sin_psi(static_cast<double>(i) / (p.module_count - 1));
    const VectorXd tau = VectorXd::Zero(p.module_count);
    double t = 0.0;
    for (int k = 0; k < 2000; ++k) {  // 10 s
      t += p.control_period;
      ASSERT_EQ(c.step(t, q, tau), StepStatus::kOk);
    }
    for (int r = 0; r < 2; ++r) {
      const double expected = source == AbsitionSource::kMeasured ? d : 0.0;
      EXPECT_NEAR(c.region(Plane::kLateral, r).deviation, expected, 1e-12) << to_string(source) << " region " << r;
      // The first step only starts the clock: 1999 steps integrate.
      EXPECT_NEAR(c.region(Plane::kLateral, r).absition, (10.0 - p.control_period) * expected, 1e-9)
          << to_string(source) << " region " << r;
    }
  }
  // Kept per region only.
  ControllerParams window = standing_halves(Strategy::kNominal);
  window.absition_source = AbsitionSource::kMeasured;
  window.absition_frame = AbsitionFrame::kWindow;
  const auto errors = validate(window);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].parameter, "absition_source");
  EXPECT_EQ(errors[0].message,
            "expected 'desired' with absition_frame 'window' ('measured' is kept per body region), got 'measured'");
}
