#pragma once
/// The series-elastic module, as pure functions: raw feedback <-> joint state, joint command ->
/// module command with limits, and the actuator's own dynamics (used by the simulator).

#include <cmath>
#include <cstdint>

#include "snake_dc/hal/module_calibration.hpp"

namespace snake_dc::hal {

/// What a module reports, in its own frame.
struct RawFeedback {
  std::uint16_t id = 0;
  double output_angle = 0.0;       ///< rad
  double spring_deflection = 0.0;  ///< motor angle - output angle, rad
  double motor_angle = 0.0;        ///< rad
  double velocity = 0.0;           ///< output, rad/s
  double temperature = 0.0;        ///< deg C
  std::uint32_t fault_flags = 0;
};

/// Module command modes (values match snake_msgs ModuleCommand MODE_*).
enum class ModuleMode : std::uint8_t { kPosition = 0, kHold = 1, kLimp = 2 };

/// What a module is told, in its own frame.
struct RawCommand {
  std::uint16_t id = 0;
  ModuleMode mode = ModuleMode::kHold;
  double position = 0.0;      ///< rad
  double velocity = 0.0;      ///< rad/s feed-forward
  double torque_limit = 0.0;  ///< N·m
};

/// A joint's state in the controller's frame.
struct JointSample {
  double position = 0.0;  ///< rad
  double velocity = 0.0;  ///< rad/s (unfiltered; see VelocityFilter)
  double effort = 0.0;    ///< SEA spring torque on the output, N·m
};

/// Spring torque from deflection: tau = k * (motor - output), N·m.
inline double spring_torque(double stiffness, double deflection) { return stiffness * deflection; }

/// Raw module feedback -> joint state (angle, velocity, torque from spring deflection).
inline JointSample joint_from_feedback(const ModuleCalibration& c, const RawFeedback& f) {
  JointSample j;
  j.position = c.direction * (f.output_angle - c.zero_offset);
  j.velocity = c.direction * f.velocity;
  j.effort = c.direction * (spring_torque(c.spring_stiffness, f.spring_deflection) - c.torque_offset);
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
RawCommand limited_command(const ModuleCalibration& c, double joint_position, double joint_velocity,
                           double previous_joint_position, double dt, std::uint32_t& limits,
                           double& applied_joint_position);

/// Actuator parameters of the module's internal motor and position loop.
struct SeaActuatorParams {
  double position_gain = 60.0;     ///< Kp of the motor position loop, N·m/rad
  double velocity_gain = 1.5;      ///< Kd, N·m·s/rad
  double motor_inertia = 0.004;    ///< reflected rotor inertia at the output, kg·m²
  double spring_stiffness = 35.0;  ///< k, N·m/rad
  double spring_damping = 0.05;    ///< spring damping, N·m·s/rad
  double torque_limit = 7.0;       ///< motor torque clamp, N·m
};

/// Motor-side state of one actuator.
struct SeaActuatorState {
  double motor_angle = 0.0;     ///< rad
  double motor_velocity = 0.0;  ///< rad/s
};

/// Motor torque the position loop commands (clamped to +-torque_limit), N·m.
inline double position_loop_torque(const SeaActuatorParams& p, const SeaActuatorState& s,
                                   double setpoint, double setpoint_velocity) {
  const double t = p.position_gain * (setpoint - s.motor_angle) +
                   p.velocity_gain * (setpoint_velocity - s.motor_velocity);
  return std::fmax(-p.torque_limit, std::fmin(p.torque_limit, t));
}

/// Torque the spring applies to the output (and minus it to the motor), N·m.
inline double spring_output_torque(const SeaActuatorParams& p, const SeaActuatorState& s,
                                   double output_angle, double output_velocity) {
  return p.spring_stiffness * (s.motor_angle - output_angle) +
         p.spring_damping * (s.motor_velocity - output_velocity);
}

/// Advances the motor by dt (semi-implicit Euler) under the position loop and the spring, with
/// the output at (output_angle, output_velocity). Returns the spring torque on the output;
/// `motor_torque`, when given, receives the loop's (clamped) motor torque of this step.
/// limp: motor torque zero (the joint is back-drivable through the spring).
double step_actuator(const SeaActuatorParams& p, SeaActuatorState& s, double setpoint,
                     double setpoint_velocity, bool limp, double output_angle,
                     double output_velocity, double dt, double* motor_torque = nullptr);

/// First-order low-pass on velocity, cutoff in Hz (0 disables filtering).
class VelocityFilter {
 public:
  explicit VelocityFilter(double cutoff_hz = 20.0) : cutoff_hz_(cutoff_hz) {}
  /// Filters one sample taken dt seconds after the previous one.
  double update(double velocity, double dt) {
    if (!initialised_ || cutoff_hz_ <= 0.0 || dt <= 0.0) {
      value_ = velocity;
      initialised_ = true;
      return value_;
    }
    const double rc = 1.0 / (2.0 * M_PI * cutoff_hz_);
    value_ += dt / (rc + dt) * (velocity - value_);
    return value_;
  }
  void reset() { initialised_ = false; }

 private:
  double cutoff_hz_;
  double value_ = 0.0;
  bool initialised_ = false;
};

}  // namespace snake_dc::hal
