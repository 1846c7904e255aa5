#pragma once
/// The series-elastic actuator's physics, as pure functions: the module's motor position loop,
/// the spring between motor and output, and one integration step (the simulator's actuator; the
/// HAL reads torque from the spring's deflection with spring_torque).

#include <cmath>

namespace snake_dc::modules {

/// Spring torque from deflection: tau = k * (motor - output), N·m.
inline double spring_torque(double stiffness, double deflection) { return stiffness * deflection; }

/// Actuator parameters of the module's internal motor and position loop.
struct SeaActuatorParams {
  double position_gain = 60.0;     ///< Kp of the motor position loop, N·m/rad
  double velocity_gain = 1.5;      ///< Kd, N·m·s/rad
  double motor_inertia = 0.004;    ///< reflected rotor inertia at the output, kg·m²
  double spring_stiffness = 35.0;  ///< k, N·m/rad
  double spring_damping = 0.05;    ///< spring damping, N·m·s/rad
  double torque_limit = 7.0;       ///< motor torque clamp, N·m
  /// The motor side's speed limit at the output, rad/s (0: none): the geared motor cannot turn
  /// faster, however far its set point runs ahead (the SEA Snake's joints: 2.2089).
  double max_velocity = 0.0;
};

/// Motor-side state of one actuator.
struct SeaActuatorState {
  double motor_angle = 0.0;     ///< rad
  double motor_velocity = 0.0;  ///< rad/s
};

/// Motor torque the position loop commands (clamped to +-torque_limit), N·m.
inline double position_loop_torque(const SeaActuatorParams& p, const SeaActuatorState& s, double setpoint,
                                   double setpoint_velocity) {
  const double t =
      p.position_gain * (setpoint - s.motor_angle) + p.velocity_gain * (setpoint_velocity - s.motor_velocity);
  return std::fmax(-p.torque_limit, std::fmin(p.torque_limit, t));
}

/// Torque the spring applies to the output (and minus it to the motor), N·m.
inline double spring_output_torque(const SeaActuatorParams& p, const SeaActuatorState& s, double output_angle,
                                   double output_velocity) {
  return p.spring_stiffness * (s.motor_angle - output_angle) + p.spring_damping * (s.motor_velocity - output_velocity);
}

/// Advances the motor by dt (semi-implicit Euler) under the position loop and the spring, with
/// the output at (output_angle, output_velocity). Returns the spring torque on the output;
/// `motor_torque`, when given, receives the loop's (clamped) motor torque of this step.
/// limp: motor torque zero (the joint is back-drivable through the spring). With max_velocity > 0
/// the motor's speed is clamped to +-max_velocity after the torque step.
double step_actuator(const SeaActuatorParams& p, SeaActuatorState& s, double setpoint, double setpoint_velocity,
                     bool limp, double output_angle, double output_velocity, double dt, double* motor_torque = nullptr);

}  // namespace snake_dc::modules
