#pragma once
/// Per-module calibration of a series-elastic snake module, and its YAML file format.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake_dc::hal {

/// How one module maps to a joint, and its limits (joint frame, SI units).
struct ModuleCalibration {
  std::uint16_t id = 0;             ///< bus address
  int order = 0;                    ///< position along the body, 0 = head
  std::string joint_name;           ///< JointState name, default "joint_<order+1, two digits>"
  double direction = 1.0;           ///< +1 or -1: joint angle = direction * (raw - zero_offset)
  double zero_offset = 0.0;         ///< raw output angle at joint zero, rad
  double spring_stiffness = 35.0;   ///< torsional spring k, N·m/rad (torque = k * deflection)
  double torque_offset = 0.0;       ///< spring torque reading at zero load, N·m (module frame)
  double position_min = -M_PI / 2;  ///< rad
  double position_max = M_PI / 2;   ///< rad
  double velocity_limit = 3.0;      ///< rad/s: set points are slewed at most this fast
  double torque_limit = 7.0;        ///< N·m, sent to the module as its output torque clamp
};

/// The robot's modules, ordered head to tail.
struct RobotCalibration {
  std::vector<ModuleCalibration> modules;
};

/// Thrown when a calibration file is invalid; what() names file, line, key and expectation.
class CalibrationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads a calibration YAML file:
///   defaults: {spring_stiffness: 35.0, ...}     # optional, applied to every module
///   modules:
///     - {id: 1, order: 0, direction: 1, zero_offset: 0.0, position_limits: [-1.57, 1.57]}
/// Checks: ids unique, orders exactly 0..N-1, direction +-1, stiffness > 0, limits ordered.
RobotCalibration load_calibration(const std::string& path);

/// The default CMU SEA snake calibration for `module_count` modules: ids 1..N in body order.
RobotCalibration default_calibration(int module_count);

/// Every violation of the rules above (empty when valid); `source` prefixes the messages.
std::vector<std::string> validate(const RobotCalibration& calibration, const std::string& source);

}  // namespace snake_dc::hal
