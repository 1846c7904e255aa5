#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "snake_dc/controller/directional_compliance.hpp"
#include "snake_dc/controller/shape_admittance.hpp"

using namespace snake_dc::controller;

namespace {

// Closed-form step response of M x'' + B x' + K x = F from rest (underdamped).
double underdamped_response(double m, double b, double k, double f, double t) {
  const double wn = std::sqrt(k / m);
  const double zeta = b / (2.0 * std::sqrt(k * m));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return f / k *
         (1.0 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t)));
}

}  // namespace

TEST(ShapeAdmittance, ConstantForceMatchesClosedFormSecondOrderResponse) {
  const AdmittanceGains g{0.5, 1.0, 8.0};  // wn = 4 rad/s, zeta = 0.25
  const double a0 = 0.6;
  const double force = 0.8;
  const double dt = 1e-4;
  AmplitudeState s{a0, 0.0};
  double peak = a0;
  double max_error = 0.0;
  double last_outside = 0.0;  // last time outside the 2 % band
  const double steady = a0 + force / g.stiffness;
  for (int i = 1; i <= 300000; ++i) {
    s = admittance_step(g, a0, force, dt, ComplianceMode::kNominal, s, -10.0, 10.0);
    const double t = i * dt;
    max_error = std::max(max_error, std::abs(s.amplitude - a0 - underdamped_response(0.5, 1.0, 8.0, force, t)));
    peak = std::max(peak, s.amplitude);
    if (std::abs(s.amplitude - steady) > 0.02 * (force / g.stiffness)) last_outside = t;
  }
  EXPECT_LT(max_error, 1e-3 * force / g.stiffness);
  EXPECT_NEAR(s.amplitude, steady, 1e-9);  // steady state A0 + F/K
  const double zeta = 0.25;
  const double overshoot = std::exp(-M_PI * zeta / std::sqrt(1.0 - zeta * zeta));
  EXPECT_NEAR((peak - steady) / (force / g.stiffness), overshoot, 2e-3);
  // 2 % settling: the response stays inside the band once the envelope does, and it leaves the
  // band for the last time within one half damped period before that.
  const double wn = 4.0;
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double envelope_settle = -std::log(0.02 * std::sqrt(1.0 - zeta * zeta)) / (zeta * wn);
  EXPECT_LE(last_outside, envelope_settle + 1e-3);
  EXPECT_GE(last_outside, envelope_settle - M_PI / wd);
}

TEST(ShapeAdmittance, PdcNeverLetsAmplitudeFallAndNdcNeverRise) {
  const AdmittanceGains g{0.5, 1.0, 8.0};
  for (auto mode : {ComplianceMode::kPositive, ComplianceMode::kNegative}) {
    AmplitudeState s{0.6, 0.0};
    double previous = s.amplitude;
    for (int i = 0; i < 20000; ++i) {
      const double force = 2.0 * std::sin(0.003 * i) + 0.7 * std::sin(0.05 * i);
      s = admittance_step(g, 0.6, force, 1e-3, mode, s, -10.0, 10.0);
      if (mode == ComplianceMode::kPositive) {
        ASSERT_GE(s.amplitude, previous);
        ASSERT_GE(s.rate, 0.0);
      } else {
        ASSERT_LE(s.amplitude, previous);
        ASSERT_LE(s.rate, 0.0);
      }
      previous = s.amplitude;
    }
  }
}

TEST(ShapeAdmittance, ClampsAmplitudeAndHoldsRate) {
  const AdmittanceGains g{0.5, 1.0, 8.0};
  AmplitudeState s{0.6, 0.0};
  for (int i = 0; i < 10000; ++i) s = admittance_step(g, 0.6, 100.0, 1e-3, ComplianceMode::kNominal, s, -1.0, 1.0);
  EXPECT_DOUBLE_EQ(s.amplitude, 1.0);
  EXPECT_DOUBLE_EQ(s.rate, 0.0);
}

TEST(DirectionalCompliance, FilterTable) {
  EXPECT_EQ(filter_rate(ComplianceMode::kNominal, -0.3), -0.3);
  EXPECT_EQ(filter_rate(ComplianceMode::kNominal, 0.3), 0.3);
  EXPECT_EQ(filter_rate(ComplianceMode::kPositive, -0.3), 0.0);
  EXPECT_EQ(filter_rate(ComplianceMode::kPositive, 0.3), 0.3);
  EXPECT_EQ(filter_rate(ComplianceMode::kNegative, -0.3), -0.3);
  EXPECT_EQ(filter_rate(ComplianceMode::kNegative, 0.3), 0.0);
}

TEST(DirectionalCompliance, DynamicalSystemTransitionTable) {
  const double lo = -1.0, hi = 2.0;
  using M = ComplianceMode;
  struct Row {
    M from;
    double absition;
    M to;
  };
  const Row rows[] = {
      {M::kNominal, 0.0, M::kNominal},     {M::kNominal, -0.99, M::kNominal},  {M::kNominal, 1.99, M::kNominal},
      {M::kNominal, -1.01, M::kPositive},  {M::kNominal, 2.01, M::kNegative},  {M::kPositive, -5.0, M::kPositive},
      {M::kPositive, -1e-9, M::kPositive}, {M::kPositive, 0.0, M::kNominal},   {M::kPositive, 3.0, M::kNominal},
      {M::kNegative, 5.0, M::kNegative},   {M::kNegative, 1e-9, M::kNegative}, {M::kNegative, 0.0, M::kNominal},
      {M::kNegative, -3.0, M::kNominal},
  };
  for (const auto& r : rows)
    EXPECT_EQ(next_mode(r.from, r.absition, lo, hi), r.to) << to_string(r.from) << " at " << r.absition;
  for (double a : {-5.0, 0.0, 5.0}) {
    EXPECT_EQ(mode_for(Strategy::kNominal, M::kNegative, a, lo, hi), M::kNominal);
    EXPECT_EQ(mode_for(Strategy::kPositive, M::kNominal, a, lo, hi), M::kPositive);
    EXPECT_EQ(mode_for(Strategy::kNegative, M::kNominal, a, lo, hi), M::kNegative);
  }
}

TEST(DirectionalCompliance, ExitRuleTransitionTables) {
  const double lo = -1.0, hi = 2.0;
  using M = ComplianceMode;
  struct Row {
    M from;
    double absition;
    M zero, threshold, substituted;
  };
  // Entry is the same under every rule; the way back differs only for "threshold".
  const Row rows[] = {
      {M::kNominal, -1.01, M::kPositive, M::kPositive, M::kPositive},
      {M::kNominal, 2.01, M::kNegative, M::kNegative, M::kNegative},
      {M::kNominal, 0.5, M::kNominal, M::kNominal, M::kNominal},
      {M::kPositive, -1.01, M::kPositive, M::kPositive, M::kPositive},
      {M::kPositive, -1.0, M::kPositive, M::kNominal, M::kPositive},
      {M::kPositive, -0.5, M::kPositive, M::kNominal, M::kPositive},
      {M::kPositive, 0.0, M::kNominal, M::kNominal, M::kNominal},
      {M::kNegative, 2.01, M::kNegative, M::kNegative, M::kNegative},
      {M::kNegative, 2.0, M::kNegative, M::kNominal, M::kNegative},
      {M::kNegative, 1.0, M::kNegative, M::kNominal, M::kNegative},
      {M::kNegative, 0.0, M::kNominal, M::kNominal, M::kNominal},
  };
  for (const auto& r : rows) {
    EXPECT_EQ(next_mode(r.from, r.absition, lo, hi, ExitRule::kZero), r.zero)
        << to_string(r.from) << " at " << r.absition;
    EXPECT_EQ(next_mode(r.from, r.absition, lo, hi, ExitRule::kThreshold), r.threshold)
        << to_string(r.from) << " at " << r.absition;
    EXPECT_EQ(next_mode(r.from, r.absition, lo, hi, ExitRule::kSubstituted), r.substituted)
        << to_string(r.from) << " at " << r.absition;
  }
}

TEST(DirectionalCompliance, AbsitionRateSubstitutesTheThresholdOnlyInDirectionalCompliance) {
  const double a0 = 0.6, lo = -1.2, hi = 1.2, deviation = 0.05;  // A_d - A0 - c
  for (ExitRule rule : {ExitRule::kZero, ExitRule::kThreshold, ExitRule::kSubstituted})
    EXPECT_DOUBLE_EQ(absition_rate(rule, ComplianceMode::kNominal, deviation, a0, lo, hi), deviation);
  for (ExitRule rule : {ExitRule::kZero, ExitRule::kThreshold}) {
    EXPECT_DOUBLE_EQ(absition_rate(rule, ComplianceMode::kPositive, deviation, a0, lo, hi), deviation);
    EXPECT_DOUBLE_EQ(absition_rate(rule, ComplianceMode::kNegative, deviation, a0, lo, hi), deviation);
  }
  // A_d - A_thresh: (A0 + 0.05) - (-1.2) in PDC, (A0 + 0.05) - 1.2 in NDC.
  EXPECT_DOUBLE_EQ(absition_rate(ExitRule::kSubstituted, ComplianceMode::kPositive, deviation, a0, lo, hi), 0.65 + 1.2);
  EXPECT_DOUBLE_EQ(absition_rate(ExitRule::kSubstituted, ComplianceMode::kNegative, deviation, a0, lo, hi), 0.65 - 1.2);
}

TEST(DirectionalCompliance, NamesParseBack) {
  for (AbsitionFrame f : {AbsitionFrame::kWindow, AbsitionFrame::kRegion})
    EXPECT_EQ(absition_frame_from_string(to_string(f)), f);
  for (ExitRule r : {ExitRule::kZero, ExitRule::kThreshold, ExitRule::kSubstituted})
    EXPECT_EQ(exit_rule_from_string(to_string(r)), r);
  EXPECT_FALSE(absition_frame_from_string("rank"));
  EXPECT_FALSE(exit_rule_from_string("never"));
}

TEST(DirectionalCompliance, DsPdcRestsInPdcAndRelaxesThroughNdc) {
  const double lo = -1.0, hi = 2.0;
  using M = ComplianceMode;
  struct Row {
    M from;
    double absition;
    ExitRule rule;
    M to;
  };
  const Row rows[] = {
      {M::kPositive, 0.0, ExitRule::kZero, M::kPositive},      {M::kPositive, -5.0, ExitRule::kZero, M::kPositive},
      {M::kPositive, 2.01, ExitRule::kZero, M::kNegative},     {M::kPositive, 1.99, ExitRule::kZero, M::kPositive},
      {M::kNegative, 0.5, ExitRule::kZero, M::kNegative},      {M::kNegative, 0.0, ExitRule::kZero, M::kPositive},
      {M::kNegative, 2.0, ExitRule::kThreshold, M::kPositive}, {M::kNegative, 2.01, ExitRule::kThreshold, M::kNegative},
      {M::kNominal, 0.0, ExitRule::kZero, M::kPositive},  // NC is no mode of ds_pdc: back to rest
  };
  for (const auto& r : rows)
    EXPECT_EQ(next_mode(r.from, r.absition, lo, hi, r.rule, M::kPositive), r.to)
        << to_string(r.from) << " at " << r.absition;
  EXPECT_EQ(initial_mode(Strategy::kDynamicalSystemPdc), M::kPositive);
  EXPECT_EQ(mode_for(Strategy::kDynamicalSystemPdc, M::kPositive, 2.5, lo, hi), M::kNegative);
  EXPECT_EQ(mode_for(Strategy::kDynamicalSystem, M::kNominal, 2.5, lo, hi), M::kNegative);
  EXPECT_EQ(strategy_from_string("ds_pdc"), Strategy::kDynamicalSystemPdc);
  EXPECT_EQ(to_string(Strategy::kDynamicalSystemPdc), "ds_pdc");
  EXPECT_EQ(strategy_names(), "nc, pdc, ndc, ds or ds_pdc");
}
