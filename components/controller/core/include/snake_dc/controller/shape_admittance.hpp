#pragma once
/// Shape-based compliance on one window's amplitude: M A'' + B A' + K (A - A0) = F.

#include "snake_dc/controller/types.hpp"

namespace snake_dc::controller {

/// Admittance gains of the amplitude dynamics (all > 0).
struct AdmittanceGains {
  double mass = 0.5;       ///< M, N·m·s²/rad
  double damping = 3.0;    ///< B, N·m·s/rad
  double stiffness = 5.0;  ///< K, N·m/rad
};

/// Amplitude state of one window.
struct AmplitudeState {
  double amplitude = 0.0;  ///< A, rad
  double rate = 0.0;       ///< dA/dt as integrated (after the filter), rad/s
};

/// One semi-implicit Euler step of length dt (s) under generalised force F (N·m), with the
/// directional filter of `mode` on the new rate (a filtered-out rate is held at zero, so the
/// window does not accumulate acceleration against the filter) and the amplitude clamped to
/// [amplitude_min, amplitude_max] (the rate is zeroed at a clamp).
AmplitudeState admittance_step(const AdmittanceGains& gains, double nominal_amplitude, double force, double dt,
                               ComplianceMode mode, AmplitudeState state, double amplitude_min, double amplitude_max);

}  // namespace snake_dc::controller
