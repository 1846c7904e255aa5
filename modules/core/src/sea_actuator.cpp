#include "snake_dc/modules/sea_actuator.hpp"

namespace snake_dc::modules {

double step_actuator(const SeaActuatorParams& p, SeaActuatorState& s, double setpoint, double setpoint_velocity,
                     bool limp, double output_angle, double output_velocity, double dt, double* motor_torque) {
  const double spring = spring_output_torque(p, s, output_angle, output_velocity);
  const double motor = limp ? 0.0 : position_loop_torque(p, s, setpoint, setpoint_velocity);
  if (motor_torque != nullptr) *motor_torque = motor;
  s.motor_velocity += dt * (motor - spring) / p.motor_inertia;
  if (p.max_velocity > 0) s.motor_velocity = std::fmax(-p.max_velocity, std::fmin(p.max_velocity, s.motor_velocity));
  s.motor_angle += dt * s.motor_velocity;
  return spring_output_torque(p, s, output_angle, output_velocity);
}

}  // namespace snake_dc::modules
