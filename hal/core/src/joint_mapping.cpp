#include "snake_dc/hal/joint_mapping.hpp"

#include <algorithm>
#include <cmath>

namespace snake_dc::hal {

modules::RawCommand limited_command(const ModuleCalibration& c, double joint_position, double joint_velocity,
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
  modules::RawCommand command;
  command.id = c.id;
  command.mode = modules::ModuleMode::kPosition;
  command.position = raw_position(c, position);
  command.velocity = c.direction * velocity;
  command.torque_limit = c.torque_limit;
  return command;
}

}  // namespace snake_dc::hal
