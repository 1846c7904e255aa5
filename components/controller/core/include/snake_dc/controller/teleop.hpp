#pragma once
/// Teleoperation: a velocity command (ROS geometry_msgs/Twist: linear.x, linear.y, angular.z)
/// turned into the gait the controller runs, with a deadman. Pure: times are the controller's
/// gait clock (s), so a lockstep run is deterministic.
///
///   linear.x   runs the forward gait (the one running when teleop began) at temporal frequency
///              omega * linear.x / max_linear: speed and direction along the body
///   angular.z  while moving: a steering offset kappa = -max_offset * angular.z / max_angular on
///              the lateral plane (a positive offset turns a forward crawl clockwise; the sign
///              flips when reversing, so angular.z > 0 means counter-clockwise, REP 103); at
///              linear.x = 0: the turn-in-place gait at omega * angular.z / max_angular
///   linear.y   the sidewinding gait at omega * linear.y / max_linear (when |y| >= |x|)
/// Speed, amplitude and offset ramp over ramp_time, so a start grows the wave from a straight
/// body and a stop (a zero command, or none for `timeout`) slows the wave and straightens the
/// body together: no freeze in a bent shape. A change of motion (forward, sidewind, turn) ramps
/// to a straight standstill first and grows the new gait from there, so no gait change jumps.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "snake_dc/controller/gait_library.hpp"

namespace snake_dc::controller {

struct TeleopParams {
  double max_linear = 0.05;  ///< |linear.x| and |linear.y| that run the gait at its full omega, m/s (> 0)
  double max_angular = 0.5;  ///< |angular.z| of the full offset or turn-in-place omega, rad/s (> 0)
  double max_offset = 0.3;   ///< steering offset at full angular.z, rad (>= 0)
  double timeout = 0.5;      ///< no command this long: slow to a stop, s (> 0)
  double ramp_time = 1.0;    ///< s from a standstill to full speed and back (> 0)
};

/// The planar part of a Twist that teleop reads, m/s and rad/s.
struct TeleopCommand {
  double linear_x = 0.0;
  double linear_y = 0.0;
  double angular_z = 0.0;
};

/// Which joystick axes drive which velocity, and the button that must be held (teleop_twist_joy's
/// enable_button). An axis index < 0 is unused. Scales multiply max_linear / max_angular.
struct JoyMapping {
  int enable_button = 4;
  int axis_linear_x = 1, axis_linear_y = 2, axis_angular_z = 0;
  double scale_linear_x = 1.0, scale_linear_y = 1.0, scale_angular_z = 1.0;
};

/// The command a Joy message asks for: axes (-1..1, clamped) x scale x the limits; nullopt while the
/// enable button is not held (or the message lacks it): then nothing feeds the deadman.
std::optional<TeleopCommand> joy_command(const JoyMapping& mapping, const TeleopParams& limits, const float* axes,
                                         std::size_t axis_count, const std::int32_t* buttons, std::size_t button_count);

enum class TeleopMotion { kStopped, kForward, kSidewind, kTurnInPlace };
/// "stopped", "forward", "sidewind", "turn_in_place".
const char* to_string(TeleopMotion motion);

class Teleop {
 public:
  /// `forward` is the gait linear.x runs; `sidewind` and `turn` may be absent (a planar robot),
  /// and commands that need them are then refused.
  Teleop(const TeleopParams& params, NamedGait forward, std::optional<NamedGait> sidewind,
         std::optional<NamedGait> turn);

  /// Takes a command at `time`; returns why not ("" when taken). A finite value beyond
  /// max_linear / max_angular is clamped to it, each component on its own (as ROS's
  /// diff_drive_controller and nav2's velocity smoother do: teleop_twist_keyboard sends 0.5 m/s
  /// and 1 rad/s by default); clamped() says whether the last one taken was. Refused: non-finite
  /// values, or a motion this robot has no gait for. A refused command changes nothing (the
  /// deadman keeps counting from the last one taken).
  std::string command(double time, const TeleopCommand& c);
  /// Whether the last command taken was clamped to the limits.
  bool clamped() const { return clamped_; }

  /// The gait at `time`, `dt` after the previous update (ramps advance by dt).
  struct Output {
    TeleopMotion motion = TeleopMotion::kStopped;
    GaitParams lateral;
    GaitParams dorsal;
  };
  Output update(double time, double dt);

  /// The motion running now and the ramps' state (for ControllerState and tests).
  TeleopMotion motion() const { return motion_; }
  double speed_fraction() const { return speed_; }       ///< signed omega / the gait's, -1..1
  double amplitude_fraction() const { return engage_; }  ///< amplitude / the gait's, 0..1
  double offset() const { return offset_; }              ///< steering offset, rad
  /// Whether the deadman has stopped the motion (no command for timeout).
  bool timed_out(double time) const { return time - last_command_ > params_.timeout; }

 private:
  const NamedGait& gait_of(TeleopMotion m) const;

  TeleopParams params_;
  NamedGait forward_;
  std::optional<NamedGait> sidewind_, turn_;
  TeleopCommand target_;
  TeleopMotion wanted_ = TeleopMotion::kStopped;
  double last_command_ = -1e300;
  TeleopMotion motion_ = TeleopMotion::kStopped;
  double speed_ = 0.0, engage_ = 0.0, offset_ = 0.0;
  bool clamped_ = false;
};

}  // namespace snake_dc::controller
