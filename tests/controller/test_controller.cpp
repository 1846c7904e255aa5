#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "snake_dc/controller/directional_compliance.hpp"
#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/controller/serpenoid.hpp"

using namespace snake_dc::controller;
using Eigen::VectorXd;

namespace {

ControllerParams planar_params() {
  ControllerParams p;  // the paper's defaults: 16 modules, A0 = pi/5, lateral plane only
  return p;
}

ControllerParams spatial_params() {
  ControllerParams p;
  p.planar = false;
  p.dorsal.gait.amplitude = 0.0;  // rock pile: dorsal A0 = 0
  p.dorsal.gait.phase = 0.5;
  return p;
}

double body_s(int i, int n) { return static_cast<double>(i) / (n - 1); }

// Runs the controller for `seconds` with a torque given per time and joint.
template <class TorqueFn>
void run(DirectionalComplianceController& c, double t0, double seconds, TorqueFn torque) {
  const int n = c.params().module_count;
  VectorXd q = VectorXd::Zero(n), tau(n);
  const double dt = c.params().control_period;
  const int steps = static_cast<int>(std::lround(seconds / dt));
  for (int k = 1; k <= steps; ++k) {
    const double t = t0 + k * dt;
    for (int i = 0; i < n; ++i) tau[i] = torque(t, i);
    ASSERT_EQ(c.step(t, q, tau), StepStatus::kOk);
  }
}

}  // namespace

TEST(Controller, ZeroTorqueGivesExactSerpenoidAndNominalAmplitude) {
  for (const auto& params : {planar_params(), spatial_params()}) {
    DirectionalComplianceController c(params);
    const int n = params.module_count;
    const VectorXd zero = VectorXd::Zero(n);
    for (int k = 0; k <= 4000; ++k) {
      const double t = k * params.control_period;
      ASSERT_EQ(c.step(t, zero, zero), StepStatus::kOk);
      for (int i = 0; i < n; ++i) {
        const Plane plane = (i % 2 == 0) ? Plane::kLateral : Plane::kDorsal;
        const bool moving = plane == Plane::kLateral || !params.planar;
        const GaitParams& g = params.plane(plane).gait;
        const double expected =
            moving ? serpenoid_angle(g.offset, g.amplitude,
                                     wave_phase(g.spatial_frequency, body_s(i, n), g.temporal_frequency * t, g.phase))
                   : 0.0;
        ASSERT_NEAR(c.setpoints()[i], expected, 1e-12) << "joint " << i << " t " << t;
      }
    }
    for (Plane plane : {Plane::kLateral, Plane::kDorsal})
      for (const auto& w : c.windows(plane)) {
        EXPECT_DOUBLE_EQ(w.amplitude, params.plane(plane).gait.amplitude);
        EXPECT_EQ(w.mode, ComplianceMode::kNominal);
      }
    if (params.planar) {
      EXPECT_EQ(c.windows(Plane::kDorsal).size(), 0u);
    }
  }
}

TEST(Controller, JacobianMatchesFiniteDifferenceOfShape) {
  // theta_i(A) = kappa + (sum_j w_ij A_j) sin psi_i; perturb one window's amplitude.
  ActivationWindows windows;
  const double eta = 2.0 * M_PI, phi = 0.3, kappa = 0.1;
  windows.configure(eta, phi, 30.0, 0.2);
  windows.update(0.8, 0.6);
  for (std::size_t j = 0; j < windows.size(); ++j) windows[j].amplitude = 0.4 + 0.1 * static_cast<double>(j);
  auto theta = [&](double s) {
    double w[kMaxWindowsPerPlane];
    windows.weights(s, w);
    double a = 0.0;
    for (std::size_t j = 0; j < windows.size(); ++j) a += w[j] * windows[j].amplitude;
    return serpenoid_angle(kappa, a, wave_phase(eta, s, 0.8, phi));
  };
  const double h = 1e-6;
  for (double s = 0.0; s <= 1.0; s += 1.0 / 15.0) {
    double w[kMaxWindowsPerPlane];
    windows.weights(s, w);
    for (std::size_t j = 0; j < windows.size(); ++j) {
      const double a = windows[j].amplitude;
      windows[j].amplitude = a + h;
      const double plus = theta(s);
      windows[j].amplitude = a - h;
      const double minus = theta(s);
      windows[j].amplitude = a;
      EXPECT_NEAR((plus - minus) / (2.0 * h), amplitude_jacobian(w[j], wave_phase(eta, s, 0.8, phi)), 1e-8);
    }
  }
}

TEST(Controller, TorquePushingJointsOutwardAlongTheWaveRaisesAmplitude) {
  // tau_i = +c sign(theta_i - kappa): the environment pushes every joint toward larger |theta|.
  auto params = planar_params();
  params.strategy = Strategy::kNominal;
  DirectionalComplianceController outward(params), inward(params);
  run(outward, 0.0, 2.0, [&](double, int i) { return 0.5 * std::copysign(1.0, outward.setpoints()[i]); });
  run(inward, 0.0, 2.0, [&](double, int i) { return -0.5 * std::copysign(1.0, inward.setpoints()[i]); });
  for (std::size_t j = 0; j < outward.windows(Plane::kLateral).size(); ++j) {
    const auto& w = outward.windows(Plane::kLateral)[j];
    if (w.coverage < 0.2) continue;  // windows just entering or leaving carry little of the body
    EXPECT_GT(w.amplitude, params.lateral.gait.amplitude + 0.01) << "window " << w.id;
    EXPECT_GT(w.force, 0.0);
  }
  for (const auto& w : inward.windows(Plane::kLateral)) {
    if (w.coverage < 0.2) continue;
    EXPECT_LT(w.amplitude, params.lateral.gait.amplitude - 0.01) << "window " << w.id;
  }
}

TEST(Controller, DynamicalSystemWalksThroughEveryTransitionPerWindow) {
  // A stationary wave (omega = 0) keeps the same windows on the body, so one window's history
  // can be scripted: push outward -> absition > upper -> NDC; release -> absition falls to 0 ->
  // NC; push inward -> absition < lower -> PDC; release -> back to NC.
  auto params = planar_params();
  params.lateral.gait.temporal_frequency = 0.0;
  params.lateral.gait.phase = 0.25;
  DirectionalComplianceController c(params);
  double sign = 0.0;
  auto torque = [&](double, int i) { return sign * 1.0 * std::copysign(1.0, c.setpoints()[i]); };
  const auto& windows = c.windows(Plane::kLateral);
  std::size_t middle = 0;
  auto mid = [&]() -> const Window& {
    for (std::size_t j = 0; j < windows.size(); ++j)
      if (windows[j].coverage > windows[middle].coverage) middle = j;
    return windows[middle];
  };
  const double upper = threshold_upper(params.lateral);
  const double lower = threshold_lower(params.lateral);
  run(c, 0.0, 0.01, torque);
  EXPECT_EQ(mid().mode, ComplianceMode::kNominal);

  double t = 0.01;
  sign = 1.0;
  bool saw_ndc = false;
  for (int i = 0; i < 4000 && !saw_ndc; ++i, t += params.control_period) {
    run(c, t, params.control_period, torque);
    if (mid().mode == ComplianceMode::kNegative) {
      saw_ndc = true;
      EXPECT_GT(mid().absition, upper);
    } else {
      ASSERT_EQ(mid().mode, ComplianceMode::kNominal);
    }
  }
  ASSERT_TRUE(saw_ndc);
  // NDC: the amplitude may only fall. An inward push drives it below A0, the absition shrinks and,
  // once it reaches zero, the window is back in NC.
  sign = -1.0;
  bool back_to_nc = false;
  double previous = mid().amplitude;
  for (int i = 0; i < 20000 && !back_to_nc; ++i, t += params.control_period) {
    run(c, t, params.control_period, torque);
    if (mid().mode == ComplianceMode::kNominal) {
      back_to_nc = true;
      EXPECT_LE(mid().absition, 0.0);
    } else {
      ASSERT_EQ(mid().mode, ComplianceMode::kNegative);
      ASSERT_LE(mid().amplitude, previous + 1e-15);
      previous = mid().amplitude;
    }
  }
  ASSERT_TRUE(back_to_nc);

  // Still pushed inward: the absition keeps falling and crosses the lower threshold -> PDC.
  bool saw_pdc = false;
  for (int i = 0; i < 8000 && !saw_pdc; ++i, t += params.control_period) {
    run(c, t, params.control_period, torque);
    if (mid().mode == ComplianceMode::kPositive) {
      saw_pdc = true;
      EXPECT_LT(mid().absition, lower);
    } else {
      ASSERT_EQ(mid().mode, ComplianceMode::kNominal);
    }
  }
  ASSERT_TRUE(saw_pdc);
  // PDC: the amplitude may only grow; an outward push brings the absition back to zero -> NC.
  sign = 1.0;
  bool pdc_to_nc = false;
  previous = mid().amplitude;
  for (int i = 0; i < 20000 && !pdc_to_nc; ++i, t += params.control_period) {
    run(c, t, params.control_period, torque);
    if (mid().mode == ComplianceMode::kNominal) {
      pdc_to_nc = true;
      EXPECT_GE(mid().absition, 0.0);
    } else {
      ASSERT_EQ(mid().mode, ComplianceMode::kPositive);
      ASSERT_GE(mid().amplitude, previous - 1e-15);
      previous = mid().amplitude;
    }
  }
  ASSERT_TRUE(pdc_to_nc);
}

TEST(Controller, PlanesSwitchIndependently) {
  auto params = spatial_params();
  params.lateral.gait.temporal_frequency = 0.0;
  params.dorsal.gait.temporal_frequency = 0.0;
  params.dorsal.gait.amplitude = 0.3;
  DirectionalComplianceController c(params);
  // Push only the dorsal joints outward: dorsal windows go to NDC, lateral stay NC.
  run(c, 0.0, 20.0, [&](double, int i) { return (i % 2 == 1) ? 1.0 * std::copysign(1.0, c.setpoints()[i]) : 0.0; });
  bool dorsal_ndc = false;
  for (const auto& w : c.windows(Plane::kDorsal)) dorsal_ndc |= w.mode == ComplianceMode::kNegative;
  EXPECT_TRUE(dorsal_ndc);
  for (const auto& w : c.windows(Plane::kLateral)) EXPECT_EQ(w.mode, ComplianceMode::kNominal);
}

TEST(Controller, FrictionCalibrationRemovesConstantOffset) {
  // A constant inward torque (like ground friction resisting bending) shifts every amplitude by the
  // same amount; without calibration the absition drifts, with it the absition stays near zero.
  auto params = planar_params();
  params.strategy = Strategy::kNominal;
  auto friction = [](DirectionalComplianceController& c) {
    return [&c](double, int i) { return -0.3 * std::sin(c.setpoints()[i] * 3.0); };
  };
  DirectionalComplianceController raw(params), calibrated(params);
  calibrated.begin_friction_calibration();
  run(calibrated, 0.0, 3.0 * 2.0 * M_PI / params.lateral.gait.temporal_frequency, friction(calibrated));
  ASSERT_TRUE(calibrated.end_friction_calibration());
  EXPECT_LT(calibrated.friction_offset(Plane::kLateral), -0.005);
  const double t0 = calibrated.time();
  run(raw, 0.0, t0, friction(raw));
  run(raw, t0, 20.0, friction(raw));
  run(calibrated, t0, 20.0, friction(calibrated));
  double raw_max = 0.0, cal_max = 0.0;
  for (const auto& w : raw.windows(Plane::kLateral))
    if (w.coverage > 0.3) raw_max = std::max(raw_max, std::abs(w.absition));
  for (const auto& w : calibrated.windows(Plane::kLateral))
    if (w.coverage > 0.3) cal_max = std::max(cal_max, std::abs(w.absition));
  EXPECT_GT(raw_max, 0.05);
  EXPECT_LT(cal_max, 0.3 * raw_max);
}

TEST(Controller, StartupCalibrationRunsOnceFromTheFirstStepForItsDuration) {
  auto params = planar_params();
  DirectionalComplianceController c(params);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(params.module_count);
  StartupCalibration none;
  EXPECT_TRUE(none.done());
  EXPECT_FALSE(none.begin_if_due(c, 0.0));
  EXPECT_FALSE(c.calibrating());

  StartupCalibration schedule(2.0);
  EXPECT_FALSE(schedule.done());
  EXPECT_TRUE(schedule.begin_if_due(c, 0.5));  // the first step starts it
  EXPECT_TRUE(c.calibrating());
  EXPECT_FALSE(schedule.begin_if_due(c, 0.6));  // once
  for (double t = 0.5; t < 2.5 - 1e-9; t += 0.005) {
    ASSERT_EQ(c.step(t, zero, zero), StepStatus::kOk);
    EXPECT_FALSE(schedule.end_if_due(c, t)) << t;  // not before 0.5 + 2.0 s
  }
  ASSERT_EQ(c.step(2.5, zero, zero), StepStatus::kOk);
  EXPECT_TRUE(schedule.end_if_due(c, 2.5));
  EXPECT_FALSE(c.calibrating());
  EXPECT_TRUE(schedule.done());
  EXPECT_FALSE(schedule.end_if_due(c, 3.0));
  EXPECT_FALSE(schedule.begin_if_due(c, 3.0));  // never again in this configuration
}

TEST(Controller, DeterministicBitForBit) {
  auto params = spatial_params();
  params.dorsal.gait.amplitude = 0.2;
  DirectionalComplianceController a(params), b(params);
  auto torque = [](double t, int i) { return 0.8 * std::sin(3.1 * t + 0.7 * i) * std::cos(0.3 * t * i); };
  run(a, 0.0, 30.0, torque);
  run(b, 0.0, 30.0, torque);
  for (int i = 0; i < params.module_count; ++i) EXPECT_EQ(a.setpoints()[i], b.setpoints()[i]);  // exact, not near
  for (Plane p : {Plane::kLateral, Plane::kDorsal}) {
    ASSERT_EQ(a.windows(p).size(), b.windows(p).size());
    for (std::size_t j = 0; j < a.windows(p).size(); ++j) {
      EXPECT_EQ(a.windows(p)[j].amplitude, b.windows(p)[j].amplitude);
      EXPECT_EQ(a.windows(p)[j].absition, b.windows(p)[j].absition);
    }
  }
}

TEST(Controller, RejectsBadInputWithoutChangingState) {
  DirectionalComplianceController c(planar_params());
  const VectorXd zero = VectorXd::Zero(16);
  ASSERT_EQ(c.step(0.0, zero, zero), StepStatus::kOk);
  ASSERT_EQ(c.step(0.1, zero, zero), StepStatus::kOk);
  const VectorXd before = c.setpoints();
  VectorXd nan = zero;
  nan[3] = std::nan("");
  VectorXd inf = zero;
  inf[0] = INFINITY;
  EXPECT_EQ(c.step(0.2, zero, nan), StepStatus::kRejectedNonFinite);
  EXPECT_EQ(c.step(0.2, inf, zero), StepStatus::kRejectedNonFinite);
  EXPECT_EQ(c.step(0.2, VectorXd::Zero(15), zero), StepStatus::kRejectedSize);
  EXPECT_EQ(c.step(0.05, zero, zero), StepStatus::kRejectedTime);
  EXPECT_EQ(c.step(NAN, zero, zero), StepStatus::kRejectedTime);
  EXPECT_EQ(c.time(), 0.1);
  for (int i = 0; i < 16; ++i) EXPECT_EQ(c.setpoints()[i], before[i]);
}

TEST(Controller, StrategyFixesModes) {
  auto params = planar_params();
  params.strategy = Strategy::kPositive;
  DirectionalComplianceController c(params);
  const VectorXd zero = VectorXd::Zero(16);
  c.step(0.0, zero, zero);
  c.step(0.005, zero, zero);
  for (const auto& w : c.windows(Plane::kLateral)) EXPECT_EQ(w.mode, ComplianceMode::kPositive);
  c.set_strategy(Strategy::kNegative);
  for (const auto& w : c.windows(Plane::kLateral)) EXPECT_EQ(w.mode, ComplianceMode::kNegative);
}

TEST(Controller, GaitChangeIsValidatedAndPhaseContinuous) {
  DirectionalComplianceController c(planar_params());
  const VectorXd zero = VectorXd::Zero(16);
  for (int k = 0; k < 100; ++k) c.step(k * 0.005, zero, zero);
  const VectorXd before = c.setpoints();
  GaitParams bad = c.params().lateral.gait;
  bad.spatial_frequency = -1.0;
  const auto errors = c.set_gait(Plane::kLateral, bad);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].parameter, "lateral.spatial_frequency");
  GaitParams faster = c.params().lateral.gait;
  faster.temporal_frequency = 3.0;
  EXPECT_TRUE(c.set_gait(Plane::kLateral, faster).empty());
  c.step(100 * 0.005, zero, zero);  // dt = 0.005 at the new omega: a small, continuous change
  EXPECT_LT((c.setpoints() - before).cwiseAbs().maxCoeff(), 0.05);
}

TEST(Controller, ConstructorRefusesInvalidParameters) {
  auto params = planar_params();
  params.lateral.stiffness = 0.0;
  try {
    DirectionalComplianceController c(params);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("lateral.stiffness: expected a finite number > 0, got 0"), std::string::npos)
        << e.what();
  }
}
