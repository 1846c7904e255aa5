#include "snake_dc/modules/module_messages.hpp"

namespace snake_dc::modules {

void to_message(const RawFeedback& f, snake_msgs::msg::ModuleFeedback& m) {
  m.id(f.id);
  m.output_angle(f.output_angle);
  m.spring_deflection(f.spring_deflection);
  m.motor_angle(f.motor_angle);
  m.velocity(f.velocity);
  m.temperature(f.temperature);
  m.fault_flags(f.fault_flags);
}

RawFeedback from_message(const snake_msgs::msg::ModuleFeedback& m) {
  return {m.id(),       m.output_angle(), m.spring_deflection(), m.motor_angle(),
          m.velocity(), m.temperature(),  m.fault_flags()};
}

void to_message(const RawCommand& c, snake_msgs::msg::ModuleCommand& m) {
  m.id(c.id);
  m.mode(static_cast<std::uint8_t>(c.mode));
  m.position(c.position);
  m.velocity(c.velocity);
  m.torque_limit(c.torque_limit);
}

RawCommand from_message(const snake_msgs::msg::ModuleCommand& m) {
  return {m.id(), static_cast<ModuleMode>(m.mode()), m.position(), m.velocity(), m.torque_limit()};
}

}  // namespace snake_dc::modules
