#pragma once
// `snakectl teleop [--speed V] [--turn W] [--rate HZ] [--script FILE]`: drives the snake from a
// terminal with teleop_twist_keyboard's keys, publishing geometry_msgs/Twist on <ns>/cmd_vel:
//     u    i    o        i/,: forward/back   j/l: turn left/right   u o m .: both
//     j    k    l        shift (U I O J K L M < >): sidewind (linear.y) instead of turning
//     m    ,    .        q/z: speed and turn x1.1 / x0.9 (w/x speed only, e/c turn only)
// any other key (k, space) stops; Ctrl-C or Ctrl-D quits (after a stop). Unlike
// teleop_twist_keyboard, the twist is re-sent at --rate, so the controller's deadman
// (cmd_vel_timeout) stops the snake only when snakectl stops or is gone.
// --script FILE: no keyboard; a YAML list of steps {duration: s, linear_x, linear_y, angular_z}
// published in turn (e.g. config/teleop/figure_eight.yaml), then a stop.

#include <string>

namespace snake_dc::snakectl {

struct TeleopOptions {
  std::string ns = "/snake";
  double speed = 0.05;  ///< |linear| at x1, m/s (the controller's teleop.max_linear)
  double turn = 0.5;    ///< |angular.z| at x1, rad/s (the controller's teleop.max_angular)
  double rate = 20.0;   ///< Hz
  std::string script;   ///< steps file; empty: the keyboard
};

/// The twist a key asks for (teleop_twist_keyboard's bindings), held between keys.
class KeyTwist {
 public:
  KeyTwist(double speed, double turn) : speed_(speed), turn_(turn) {}
  /// Takes a key; returns false for a quit key (Ctrl-C, Ctrl-D).
  bool press(char key);
  double linear_x() const { return x_ * speed_; }
  double linear_y() const { return y_ * speed_; }
  double angular_z() const { return th_ * turn_; }
  double speed() const { return speed_; }
  double turn() const { return turn_; }

 private:
  double speed_, turn_;
  double x_ = 0, y_ = 0, th_ = 0;
};

/// Runs the teleop until quit (keyboard) or the script's end; returns the exit code.
int run_teleop(const TeleopOptions& options);

}  // namespace snake_dc::snakectl
