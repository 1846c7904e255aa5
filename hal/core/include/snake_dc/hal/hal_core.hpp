#pragma once
/// The HAL's logic without middleware or clocks (the caller passes `now`, s, monotonic):
/// feedback -> joint states, joint commands -> limited module commands, command lifetime,
/// module timeout, and the safe commands of each state.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "snake_dc/hal/gyro_offset_estimator.hpp"
#include "snake_dc/hal/joint_mapping.hpp"
#include "snake_dc/hal/module_bus.hpp"
#include "snake_dc/hal/module_calibration.hpp"
#include "snake_dc/hal/velocity_filter.hpp"

namespace snake_dc::hal {

struct HalParams {
  double module_timeout = 0.25;                                ///< no feedback for this long -> fault, s (wall clock)
  double command_lifetime = 0.1;                               ///< a feedback unanswered this long gets a hold, s
  modules::ModuleMode safe_mode = modules::ModuleMode::kHold;  ///< what modules do while inactive: hold or limp
  double velocity_cutoff_hz = 20.0;                            ///< joint velocity low-pass, Hz (0: raw)
  std::size_t imu_calibration_frames = 50;                     ///< frames at rest for the gyro offsets (0: none)
};

/// Counters reported in diagnostics.
struct HalCounters {
  std::uint64_t feedback_frames = 0;
  std::uint64_t commands_received = 0;  ///< joint commands taken: each forwarded, rejected_* or dropped inactive
  std::uint64_t commands_forwarded = 0;
  std::uint64_t rejected_non_finite = 0;
  std::uint64_t rejected_wrong_length = 0;
  std::uint64_t clamped_position = 0;
  std::uint64_t slewed = 0;
  std::uint64_t clamped_velocity = 0;
  std::uint64_t stale_holds = 0;
  std::uint64_t rejected_feedback = 0;      ///< frames refused whole: ids missing/unexpected/duplicated, NaN/inf
  std::uint64_t own_stalls = 0;             ///< ticks that came a module timeout late (the HAL itself stalled)
  std::uint64_t rejected_out_of_order = 0;  ///< commands stamped before the last one forwarded (reordered or late)
};

/// Joint states in body order, ready for sensor_msgs/JointState.
struct JointStates {
  std::int64_t stamp_ns = 0;
  std::vector<double> position, velocity, effort;
  /// Each module's IMU, body order, gyro offsets removed once estimated (imu_calibrated()).
  std::vector<modules::ImuReading> imu;
  /// The IMU parts (kFieldImu* bits) that some module did not report: not readings, whatever `imu` holds.
  std::uint32_t imu_missing = 0;
};

enum class CommandResult {
  kForwarded,            ///< `out` holds the module commands to write
  kNotActive,            ///< valid, but the HAL is not active: nothing written
  kRejectedNonFinite,    ///< a NaN or infinite entry: nothing written, counted
  kRejectedWrongLength,  ///< not one entry per joint: nothing written, counted
  kRejectedOutOfOrder,   ///< stamped before the last command forwarded: nothing written, counted
};

class HalCore {
 public:
  HalCore(RobotCalibration calibration, HalParams params);

  /// Problems with who answered: missing, unexpected or duplicate ids (empty when exact).
  std::vector<std::string> check_modules(const modules::FeedbackFrame& frame) const;

  /// Activation switches between forwarding commands and the inactive safe mode; `now` starts the
  /// command lifetime (no command within it after activation is stale too).
  void set_active(bool active, double now = 0.0);
  bool active() const { return active_; }

  /// Converts a feedback frame (any module order) to joint states. Returns false with `error`
  /// if the frame does not hold exactly the calibrated modules. `immediate` receives a frame to
  /// write at once: the inactive-mode answer when not active (so a lockstep simulator keeps
  /// stepping), or the last answer again when the bus repeats a feedback already answered (the
  /// answer was lost). A repeat keeps its first arrival time for the command lifetime.
  bool on_feedback(const modules::FeedbackFrame& frame, double now, JointStates& states, std::string& error,
                   std::optional<modules::CommandFrame>& immediate);

  /// Validates and limits a joint command stamped `stamp_ns` (the joint state it answers). The
  /// velocity slew uses module time (stamps), not `now`: a lockstep simulator runs faster than
  /// the wall clock.
  /// A stamp that does not advance but belongs to a feedback seen (a repeated answer) keeps the
  /// last set point (no module time passed); an unknown one slews by the wall time since the previous command.
  /// velocity may be empty. NaN/inf or wrong length are refused whole (the modules keep their
  /// last command) and counted; out-of-limit entries are clamped/slewed and counted.
  /// A command stamped before the last one forwarded (the network reordered or delayed it) is
  /// refused and counted, unless module time itself went back (a simulator reset restarts it).
  CommandResult on_command(std::int64_t stamp_ns, const std::vector<double>& position,
                           const std::vector<double>& velocity, double now, modules::CommandFrame& out);

  /// Watchdog. Returns a hold frame for the newest feedback when it is unanswered and either it
  /// or the last command (activation, if none came since) is older than the command lifetime
  /// (active only): a lockstep simulator waits for an answer, streaming modules keep getting
  /// holds until fresh commands arrive. Sets `fault` when no feedback came for module_timeout;
  /// a tick more than module_timeout after the previous one (the HAL itself stalled) first
  /// gives the modules a fresh module_timeout (counted in own_stalls). Call it every few ms.
  std::optional<modules::CommandFrame> on_tick(double now, std::string& fault);

  /// Every module in `mode` (hold or limp), answering the newest feedback.
  modules::CommandFrame safe_frame(modules::ModuleMode mode) const;

  const HalCounters& counters() const { return counters_; }
  const RobotCalibration& calibration() const { return calibration_; }
  /// Whether the gyro offsets are estimated (from the first frames while not active).
  bool imu_calibrated() const { return gyro_offsets_.done(); }
  const GyroOffsetEstimator& gyro_offsets() const { return gyro_offsets_; }
  /// The last raw feedback in body order (empty before the first frame).
  const std::vector<modules::RawFeedback>& last_feedback() const { return last_feedback_; }
  /// "ok", "holding: stale commands" or "fault: ..." for diagnostics.
  const std::string& status() const { return status_; }
  /// Clears the time base (call on configure): the module timeout starts counting again.
  void reset(double now);

 private:
  std::uint64_t sequence_for(std::int64_t stamp_ns) const;
  bool stamp_seen(std::int64_t stamp_ns) const;  // a recent feedback had this stamp

  RobotCalibration calibration_;
  HalParams params_;
  std::vector<VelocityFilter> filters_;
  std::vector<double> last_position_;  // joint frame: the velocity of a module that reports none
  bool have_position_ = false;
  GyroOffsetEstimator gyro_offsets_;
  std::vector<double> last_setpoint_;  // joint frame, for slewing
  bool have_setpoint_ = false;
  std::int64_t last_command_stamp_ns_ = 0;  // module time of the last command, for slewing and order
  bool have_command_stamp_ = false;         // a command was forwarded since activation
  bool active_ = false;
  HalCounters counters_;
  std::vector<modules::RawFeedback> last_feedback_;
  std::int64_t last_stamp_ns_ = 0;
  double last_feedback_time_ = 0.0;
  double last_tick_time_ = 0.0;
  double last_command_time_ = 0.0;
  std::uint64_t newest_sequence_ = 0;
  bool have_newest_ = false;
  std::optional<modules::CommandFrame> last_answer_;
  bool newest_answered_ = true;
  double newest_arrival_ = 0.0;
  std::array<std::pair<std::int64_t, std::uint64_t>, 32> recent_{};  // stamp -> sequence
  std::size_t recent_next_ = 0;
  std::size_t recent_count_ = 0;
  std::string status_ = "ok";
};

}  // namespace snake_dc::hal
