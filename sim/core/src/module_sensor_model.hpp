#pragma once
// What a simulated module's sensors report: output angle with noise and encoder quantisation,
// spring deflection as a torque sensor sees it (hysteresis, zero offset and its thermal drift,
// white noise, quantisation, in that order), the winding's temperature from a first-order thermal
// model, and the fault bits latched since the last sample. Internal to the simulator core.

#include <random>
#include <vector>

#include "simulated_module.hpp"

namespace snake_dc::sim::detail {

/// Ambient temperature the winding cools toward, deg C.
constexpr double kAmbientTemperature = 25.0;
/// Winding heating per squared motor torque, deg C / (s·N²·m²).
constexpr double kHeatingPerTorqueSquared = 0.02;
/// Winding cooling rate toward ambient, 1/s.
constexpr double kCoolingRate = 0.01;

/// The winding's temperature after dt seconds at motor torque `motor_torque` (N·m), deg C.
inline double next_temperature(double temperature, double motor_torque, double dt) {
  return temperature + dt * (kHeatingPerTorqueSquared * motor_torque * motor_torque -
                             kCoolingRate * (temperature - kAmbientTemperature));
}

/// The sensors' imperfections (SimParams' noise settings).
struct SensorParams {
  double angle_noise = 0.0;           ///< std of output-angle noise, rad (0: off)
  double torque_noise = 0.0;          ///< std of sensed-torque noise, N·m (0: off)
  double encoder_resolution = 0.0;    ///< output encoder quantum, rad (0: ideal)
  double spring_stiffness = 1.0;      ///< turns torque noise into deflection noise, N·m/rad
  double torque_resolution = 0.0;     ///< quantum of the sensed torque, N·m (0: ideal)
  double torque_thermal_drift = 0.0;  ///< N·m per K of winding temperature above kAmbientTemperature
  double torque_hysteresis = 0.0;     ///< play band, N·m (0: none)
};

/// The torque sensor's output after a play band of `band` N·m: it stays at `last` until the true
/// torque leaves [last - band / 2, last + band / 2], then trails it by band / 2 (a backlash operator).
inline double play(double last, double torque, double band) {
  if (torque > last + 0.5 * band) return torque - 0.5 * band;
  if (torque < last - 0.5 * band) return torque + 0.5 * band;
  return last;
}

/// One sample of every module into `out` (ids 1..N in body order), drawing noise from `rng` in
/// module order, and clears the latched faults.
void sense_modules(const SensorParams& params, std::vector<SimulatedModule>& modules, std::mt19937_64& rng,
                   std::vector<modules::RawFeedback>& out);

}  // namespace snake_dc::sim::detail
