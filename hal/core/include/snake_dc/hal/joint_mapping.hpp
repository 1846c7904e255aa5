#pragma once
/// Between a module's frame and the controller's joint frame, as pure functions: raw feedback ->
/// joint state through the calibration, and a joint set point -> a module command within the
/// module's limits (the command limiter).

#include <cstdint>

#include "snake_dc/hal/module_calibration.hpp"
#include "snake_dc/modules/module_frames.hpp"
#include "snake_dc/modules/sea_actuator.hpp"

namespace snake_dc::hal {

/// A joint's state in the controller's frame.
struct JointSample {
  double position = 0.0;  ///< rad
  double velocity = 0.0;  ///< rad/s (unfiltered; see VelocityFilter)
  double effort = 0.0;    ///< SEA spring torque on the output, N·m
};

/// Raw module feedback -> joint state: angle; velocity (0 when the module does not report it: the
/// caller differentiates the angle then); torque from the module's own estimate where it reports one,
/// else from the spring deflection (the caller refuses a module that reports neither).
inline JointSample joint_from_feedback(const ModuleCalibration& c, const modules::RawFeedback& f) {
  JointSample j;
  j.position = c.direction * (f.output_angle - c.zero_offset);
  j.velocity = f.has(modules::kFieldVelocity) ? c.direction * f.velocity : 0.0;
  const double module_torque =
      f.has(modules::kFieldEffort) ? f.effort : modules::spring_torque(c.spring_stiffness, f.spring_deflection);
  j.effort = c.direction * (module_torque - c.torque_offset);
  return j;
}

/// Joint angle -> raw module output angle (inverse of joint_from_feedback's position map).
inline double raw_position(const ModuleCalibration& c, double joint_position) {
  return c.direction * joint_position + c.zero_offset;
}

/// Why a joint command was changed on its way to a module (bit flags, counted by the HAL).
enum CommandLimit : std::uint32_t {
  kLimitNone = 0,
  kLimitPosition = 1,  ///< clamped to [position_min, position_max]
  kLimitSlew = 2,      ///< moved at most velocity_limit * dt from the previous set point
  kLimitVelocity = 4,  ///< feed-forward velocity clamped to +-velocity_limit
};

/// A joint set point made safe for the module: position clamped to the limits, then slewed from
/// `previous` (rad) by at most velocity_limit * dt (dt < 0: not slewed, there is no previous; dt = 0:
/// stays at `previous`), feed-forward velocity clamped. `limits`
/// receives the CommandLimit bits that applied. Inputs must be finite (checked by the caller).
modules::RawCommand limited_command(const ModuleCalibration& c, double joint_position, double joint_velocity,
                                    double previous_joint_position, double dt, std::uint32_t& limits,
                                    double& applied_joint_position);

}  // namespace snake_dc::hal
