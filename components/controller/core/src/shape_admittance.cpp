#include "snake_dc/controller/shape_admittance.hpp"

#include "snake_dc/controller/directional_compliance.hpp"

namespace snake_dc::controller {

AmplitudeState admittance_step(const AdmittanceGains& gains, double nominal_amplitude, double force, double dt,
                               ComplianceMode mode, AmplitudeState state, double amplitude_min, double amplitude_max) {
  const double acceleration =
      (force - gains.damping * state.rate - gains.stiffness * (state.amplitude - nominal_amplitude)) / gains.mass;
  // Semi-implicit Euler: the new rate (filtered) moves the amplitude.
  const double rate = filter_rate(mode, state.rate + dt * acceleration);
  AmplitudeState next{state.amplitude + dt * rate, rate};
  if (next.amplitude > amplitude_max) {
    next = {amplitude_max, 0.0};
  } else if (next.amplitude < amplitude_min) {
    next = {amplitude_min, 0.0};
  }
  return next;
}

}  // namespace snake_dc::controller
