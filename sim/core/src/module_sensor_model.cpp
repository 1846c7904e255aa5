#include "module_sensor_model.hpp"

#include <cmath>

namespace snake_dc::sim::detail {

void sense_modules(const SensorParams& params, std::vector<SimulatedModule>& modules, std::mt19937_64& rng,
                   std::vector<modules::RawFeedback>& out) {
  out.resize(modules.size());
  // One distribution each for the whole sample: normal_distribution keeps its second draw, so
  // the stream of values depends on drawing them in this order (bit-for-bit determinism).
  std::normal_distribution<double> angle_noise(0.0, params.angle_noise > 0 ? params.angle_noise : 1.0);
  std::normal_distribution<double> torque_noise(0.0, params.torque_noise > 0 ? params.torque_noise : 1.0);
  for (std::size_t i = 0; i < modules.size(); ++i) {
    SimulatedModule& m = modules[i];
    modules::RawFeedback& f = out[i];
    f.id = static_cast<std::uint16_t>(i + 1);
    const double q = m.joint ? m.joint->getPosition(0) : 0.0;
    double measured = q;
    if (params.angle_noise > 0) measured += angle_noise(rng);
    if (params.encoder_resolution > 0)
      measured = std::round(measured / params.encoder_resolution) * params.encoder_resolution;
    double deflection = m.joint ? m.actuator.motor_angle - q : 0.0;
    const bool modelled = params.torque_hysteresis > 0 || params.torque_resolution > 0 || m.torque_offset != 0 ||
                          params.torque_thermal_drift != 0;
    if (modelled) {
      // What the sensor reads, as a torque: the ideal path below stays bit for bit as it was.
      const double k = params.spring_stiffness;
      if (params.torque_hysteresis > 0)
        m.sensed_torque = play(m.sensed_torque, k * deflection, params.torque_hysteresis);
      else
        m.sensed_torque = k * deflection;
      double torque =
          m.sensed_torque + m.torque_offset + params.torque_thermal_drift * (m.temperature - kAmbientTemperature);
      if (params.torque_noise > 0) torque += torque_noise(rng);
      if (params.torque_resolution > 0)
        torque = std::round(torque / params.torque_resolution) * params.torque_resolution;
      deflection = torque / k;
    } else if (params.torque_noise > 0) {
      deflection += torque_noise(rng) / params.spring_stiffness;
    }
    f.output_angle = measured;
    f.spring_deflection = deflection;
    f.motor_angle = m.joint ? m.actuator.motor_angle : 0.0;
    f.velocity = m.joint ? m.joint->getVelocity(0) : 0.0;
    f.temperature = m.temperature;
    f.fault_flags = m.faults;
    m.faults = 0;
  }
}

}  // namespace snake_dc::sim::detail
