#pragma once
/// Directional-compliance filters on the amplitude rate (paper eqs. 8, 9) and the dynamical
/// system that switches NC/PDC/NDC from the amplitude absition (section III-C), with hysteresis.

#include "snake_dc/controller/types.hpp"

namespace snake_dc::controller {

/// F(dA): NC passes it, PDC keeps only dA >= 0, NDC keeps only dA <= 0.
inline double filter_rate(ComplianceMode mode, double rate) {
  switch (mode) {
    case ComplianceMode::kPositive:
      return rate > 0.0 ? rate : 0.0;
    case ComplianceMode::kNegative:
      return rate < 0.0 ? rate : 0.0;
    case ComplianceMode::kNominal:
      break;
  }
  return rate;
}

/// The "ds" switch around a resting mode (NC for "ds", PDC for "ds_pdc"): from rest, PDC when
/// absition < lower and NDC when absition > upper (lower < 0 < upper, rad·s; a mode never switches
/// to itself). The way back to rest is the exit rule's: at zero (kZero, kSubstituted: PDC once
/// absition >= 0, NDC once <= 0) or inside the thresholds (kThreshold: PDC once >= lower, NDC once
/// <= upper).
inline ComplianceMode next_mode(ComplianceMode current, double absition, double lower, double upper,
                                ExitRule rule = ExitRule::kZero, ComplianceMode resting = ComplianceMode::kNominal) {
  const bool at_band = rule == ExitRule::kThreshold;
  if (current == resting) {
    if (absition < lower && resting != ComplianceMode::kPositive) return ComplianceMode::kPositive;
    if (absition > upper && resting != ComplianceMode::kNegative) return ComplianceMode::kNegative;
    return resting;
  }
  switch (current) {
    case ComplianceMode::kPositive:
      return absition >= (at_band ? lower : 0.0) ? resting : ComplianceMode::kPositive;
    case ComplianceMode::kNegative:
      return absition <= (at_band ? upper : 0.0) ? resting : ComplianceMode::kNegative;
    case ComplianceMode::kNominal:
      break;  // NC is only ever the resting mode
  }
  return resting;
}

/// The integrand of eq. 7, rad: `deviation` = A_d - A0 - c (amplitude minus nominal minus friction
/// offset). Under kSubstituted a window in PDC or NDC measures its amplitude against the threshold
/// instead of A0 ("these thresholds serve as new nominal amplitudes"), read literally in rad.
inline double absition_rate(ExitRule rule, ComplianceMode mode, double deviation, double nominal, double lower,
                            double upper) {
  if (rule != ExitRule::kSubstituted || mode == ComplianceMode::kNominal) return deviation;
  return deviation + nominal - (mode == ComplianceMode::kPositive ? lower : upper);
}

/// Mode a window starts in under `strategy` (NC for "ds", PDC for "ds_pdc", else the fixed mode).
inline ComplianceMode initial_mode(Strategy strategy) {
  switch (strategy) {
    case Strategy::kPositive:
    case Strategy::kDynamicalSystemPdc:
      return ComplianceMode::kPositive;
    case Strategy::kNegative:
      return ComplianceMode::kNegative;
    case Strategy::kNominal:
    case Strategy::kDynamicalSystem:
      break;
  }
  return ComplianceMode::kNominal;
}

/// Mode a window uses under `strategy`: the fixed mode, or next_mode() around its resting mode.
inline ComplianceMode mode_for(Strategy strategy, ComplianceMode current, double absition, double lower, double upper,
                               ExitRule rule = ExitRule::kZero) {
  if (strategy == Strategy::kDynamicalSystem || strategy == Strategy::kDynamicalSystemPdc)
    return next_mode(current, absition, lower, upper, rule, initial_mode(strategy));
  return initial_mode(strategy);
}

}  // namespace snake_dc::controller
