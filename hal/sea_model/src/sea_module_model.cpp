#include "snake_dc/hal/sea_module_model.hpp"

#include <algorithm>

namespace snake_dc::hal {

RawCommand limited_command(const ModuleCalibration& c, double joint_position, double joint_velocity,
                           double previous_joint_position, double dt, std::uint32_t& limits,
                           double& applied_joint_position) {
  limits = kLimitNone;
  double position = joint_position;
  if (position > c.position_max || position < c.position_min) {
    position = std::clamp(position, c.position_min, c.position_max);
    limits |= kLimitPosition;
  }
  if (dt >= 0.0) {
    const double max_step = c.velocity_limit * dt;
    const double step = position - previous_joint_position;
    if (std::abs(step) > max_step) {
      position = previous_joint_position + std::copysign(max_step, step);
      limits |= kLimitSlew;
    }
  }
  double velocity = joint_velocity;
  if (std::abs(velocity) > c.velocity_limit) {
    velocity = std::copysign(c.velocity_limit, velocity);
    limits |= kLimitVelocity;
  }
  applied_joint_position = position;
  RawCommand command;
  command.id = c.id;
  command.mode = ModuleMode::kPosition;
  command.position = raw_position(c, position);
  command.velocity = c.direction * velocity;
  command.torque_limit = c.torque_limit;
  return command;
}

double step_actuator(const SeaActuatorParams& p, SeaActuatorState& s, double setpoint,
                     double setpoint_velocity, bool limp, double output_angle,
                     double output_velocity, double dt, double* motor_torque) {
  const double spring = spring_output_torque(p, s, output_angle, output_velocity);
  const double motor = limp ? 0.0 : position_loop_torque(p, s, setpoint, setpoint_velocity);
  if (motor_torque != nullptr) *motor_torque = motor;
  s.motor_velocity += dt * (motor - spring) / p.motor_inertia;
  s.motor_angle += dt * s.motor_velocity;
  return spring_output_torque(p, s, output_angle, output_velocity);
}

}  // namespace snake_dc::hal
