#pragma once
/// The module bus contract: what one series-elastic module reports and is told, in its own frame,
/// and the frames of all modules that cross the bus. The HAL reads and writes these; the
/// simulator (on the far side of the bus) produces and consumes them. Wire form: module_messages.hpp.

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace snake_dc::modules {

/// What a module's inertial sensor reports (as HEBI's Feedback::Imu: accelerometer, gyro and the
/// module's own filtered orientation), raw: the gyro's and accelerometer's zero offsets included.
struct ImuReading {
  /// World-from-module rotation as the module's filter estimates it, quaternion x, y, z, w: roll and
  /// pitch held by gravity, yaw drifting with the gyro's residual offset.
  std::array<double, 4> orientation = {0.0, 0.0, 0.0, 1.0};
  std::array<double, 3> gyro = {};           ///< angular velocity, module frame, rad/s
  std::array<double, 3> accelerometer = {};  ///< specific force (acceleration minus gravity), module frame, m/s²
};

/// Which fields of a RawFeedback a module reported (bit flags): a bus leaves a field's bit clear
/// when the module did not send it (HEBI's field bits), and the HAL never reads such a field.
enum FeedbackField : std::uint32_t {
  kFieldOutputAngle = 1u << 0,
  kFieldSpringDeflection = 1u << 1,
  kFieldMotorAngle = 1u << 2,
  kFieldVelocity = 1u << 3,
  kFieldTemperature = 1u << 4,
  kFieldEffort = 1u << 5,  ///< the module's own output torque estimate
  kFieldImuOrientation = 1u << 6,
  kFieldImuGyro = 1u << 7,
  kFieldImuAccelerometer = 1u << 8,
};
/// What the simulated SEA modules (and the DDS bus's wire format) report: everything but effort,
/// which the HAL computes from the spring deflection.
inline constexpr std::uint32_t kFieldsOfSeaModule = kFieldOutputAngle | kFieldSpringDeflection | kFieldMotorAngle |
                                                    kFieldVelocity | kFieldTemperature | kFieldImuOrientation |
                                                    kFieldImuGyro | kFieldImuAccelerometer;

/// What a module reports, in its own frame.
struct RawFeedback {
  std::uint16_t id = 0;
  double output_angle = 0.0;                    ///< rad
  double spring_deflection = 0.0;               ///< motor angle - output angle, rad
  double motor_angle = 0.0;                     ///< rad
  double velocity = 0.0;                        ///< output, rad/s
  double temperature = 0.0;                     ///< deg C
  std::uint32_t fault_flags = 0;                ///< ModuleFault bits
  ImuReading imu;                               ///< the module's inertial sensor, on the link its joint drives
  double effort = 0.0;                          ///< output torque as the module estimates it, N·m (kFieldEffort)
  std::uint32_t reported = kFieldsOfSeaModule;  ///< FeedbackField bits of the fields that hold a reading
  /// Whether every field in `fields` (FeedbackField bits) was reported.
  bool has(std::uint32_t fields) const { return (reported & fields) == fields; }
};

/// Module command modes (values are snake_msgs ModuleCommand MODE_*; a test checks them).
enum class ModuleMode : std::uint8_t { kPosition = 0, kHold = 1, kLimp = 2 };
/// "position", "hold" or "limp" (the HAL's safe_mode parameter names the last two).
inline std::string_view to_string(ModuleMode mode) {
  return mode == ModuleMode::kPosition ? "position" : mode == ModuleMode::kHold ? "hold" : "limp";
}

/// What a module is told, in its own frame.
struct RawCommand {
  std::uint16_t id = 0;
  ModuleMode mode = ModuleMode::kHold;
  double position = 0.0;      ///< rad
  double velocity = 0.0;      ///< rad/s feed-forward
  double torque_limit = 0.0;  ///< N·m
};

/// One sample of every module that answered.
struct FeedbackFrame {
  std::uint64_t sequence = 0;  ///< increments per sample
  std::int64_t stamp_ns = 0;   ///< sample time, ns (sim time under the simulator)
  std::vector<RawFeedback> modules;
};

/// Commands for every module, answering feedback `feedback_sequence`.
struct CommandFrame {
  std::uint64_t feedback_sequence = 0;
  std::int64_t stamp_ns = 0;
  std::vector<RawCommand> modules;
};

}  // namespace snake_dc::modules
