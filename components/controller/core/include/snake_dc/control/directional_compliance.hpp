#pragma once
/// Directional-compliance filters on the amplitude rate (paper eqs. 8, 9) and the dynamical
/// system that switches NC/PDC/NDC from the amplitude absition (section III-C), with hysteresis.

#include "snake_dc/control/types.hpp"

namespace snake_dc::control {

/// F(dA): NC passes it, PDC keeps only dA >= 0, NDC keeps only dA <= 0.
inline double filter_rate(ComplianceMode mode, double rate) {
  switch (mode) {
    case ComplianceMode::kPositive: return rate > 0.0 ? rate : 0.0;
    case ComplianceMode::kNegative: return rate < 0.0 ? rate : 0.0;
    case ComplianceMode::kNominal: break;
  }
  return rate;
}

/// The "ds" switch: NC -> PDC when absition < lower, NC -> NDC when absition > upper (lower < 0 <
/// upper, rad·s). The way back to NC is the exit rule's: at zero (kZero, kSubstituted: PDC once
/// absition >= 0, NDC once <= 0) or inside the thresholds (kThreshold: PDC once >= lower, NDC once
/// <= upper).
inline ComplianceMode next_mode(ComplianceMode current, double absition, double lower,
                                double upper, ExitRule rule = ExitRule::kZero) {
  const bool at_band = rule == ExitRule::kThreshold;
  switch (current) {
    case ComplianceMode::kNominal:
      if (absition < lower) return ComplianceMode::kPositive;
      if (absition > upper) return ComplianceMode::kNegative;
      return ComplianceMode::kNominal;
    case ComplianceMode::kPositive:
      return absition >= (at_band ? lower : 0.0) ? ComplianceMode::kNominal : ComplianceMode::kPositive;
    case ComplianceMode::kNegative:
      return absition <= (at_band ? upper : 0.0) ? ComplianceMode::kNominal : ComplianceMode::kNegative;
  }
  return current;
}

/// The integrand of eq. 7, rad: `deviation` = A_d - A0 - c (amplitude minus nominal minus friction
/// offset). Under kSubstituted a window in PDC or NDC measures its amplitude against the threshold
/// instead of A0 ("these thresholds serve as new nominal amplitudes"), read literally in rad.
inline double absition_rate(ExitRule rule, ComplianceMode mode, double deviation, double nominal,
                            double lower, double upper) {
  if (rule != ExitRule::kSubstituted || mode == ComplianceMode::kNominal) return deviation;
  return deviation + nominal - (mode == ComplianceMode::kPositive ? lower : upper);
}

/// Mode a window starts in under `strategy` (NC for "ds", else the fixed mode).
inline ComplianceMode initial_mode(Strategy strategy) {
  switch (strategy) {
    case Strategy::kPositive: return ComplianceMode::kPositive;
    case Strategy::kNegative: return ComplianceMode::kNegative;
    case Strategy::kNominal:
    case Strategy::kDynamicalSystem: break;
  }
  return ComplianceMode::kNominal;
}

/// Mode a window uses under `strategy`: the fixed mode, or next_mode() for "ds".
inline ComplianceMode mode_for(Strategy strategy, ComplianceMode current, double absition,
                               double lower, double upper, ExitRule rule = ExitRule::kZero) {
  if (strategy == Strategy::kDynamicalSystem) return next_mode(current, absition, lower, upper, rule);
  return initial_mode(strategy);
}

}  // namespace snake_dc::control
