#pragma once
/// The serpenoid shape function and its amplitude Jacobian (Hirose; Travers et al. 2018).

#include <cmath>

namespace snake_dc::controller {

/// Wave phase psi = eta s - tau + phi at body position s (body lengths), where tau = integral of
/// omega dt is the plane's temporal phase, rad.
inline double wave_phase(double eta, double s, double temporal_phase, double phi) {
  return eta * s - temporal_phase + phi;
}

/// Joint angle theta = kappa + A sin(psi), rad.
inline double serpenoid_angle(double kappa, double amplitude, double psi) { return kappa + amplitude * std::sin(psi); }

/// d theta_i / d A_j = w_j(s_i) sin(psi_i): the shape Jacobian entry of joint i and window j.
inline double amplitude_jacobian(double window_weight, double psi) { return window_weight * std::sin(psi); }

}  // namespace snake_dc::controller
