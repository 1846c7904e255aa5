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

/// The "ds" switch: NC -> PDC when absition < lower, NC -> NDC when absition > upper;
/// PDC -> NC once absition >= 0; NDC -> NC once absition <= 0 (lower < 0 < upper, rad·s).
inline ComplianceMode next_mode(ComplianceMode current, double absition, double lower,
                                double upper) {
  switch (current) {
    case ComplianceMode::kNominal:
      if (absition < lower) return ComplianceMode::kPositive;
      if (absition > upper) return ComplianceMode::kNegative;
      return ComplianceMode::kNominal;
    case ComplianceMode::kPositive:
      return absition >= 0.0 ? ComplianceMode::kNominal : ComplianceMode::kPositive;
    case ComplianceMode::kNegative:
      return absition <= 0.0 ? ComplianceMode::kNominal : ComplianceMode::kNegative;
  }
  return current;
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
                               double lower, double upper) {
  if (strategy == Strategy::kDynamicalSystem) return next_mode(current, absition, lower, upper);
  return initial_mode(strategy);
}

}  // namespace snake_dc::control
