#pragma once
/// The controller's whole per-step logic, written once for the controller component (each
/// sensor_msgs/JointState) and snake_experiment's in-process trial (each HAL joint state), as
/// ros2_control's update() is one for hardware and simulation: the gait clock from the joint
/// states' stamps, a Traverse goal's command, teleop, gait and strategy changes, the control core
/// and its startup friction calibration. It knows no DDS, file format or clock: the component and
/// the trial hand it stamps, arrays and commands, and publish or record what it holds.
/// Not thread-safe: the component calls it under its lock.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "snake_dc/controller/controller_setup.hpp"
#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/controller/friction_calibration.hpp"
#include "snake_dc/controller/teleop.hpp"
#include "snake_dc/runtime/parameters.hpp"

namespace snake_dc::controller {

class ControllerLoop {
 public:
  /// Where the loop's events go (no-ops when unset): the component's log, nothing in a trial.
  struct Log {
    std::function<void(const std::string&)> info, warn, error;
  };
  /// Builds the core from `setup`; `calibration_source` names this controller in a written
  /// calibration file's comment (the startup calibration writes setup.settings.calibration_file).
  explicit ControllerLoop(const ControllerSetup& setup, Log log = {}, std::string calibration_source = "");

  /// Checks a joint state (module_count finite positions, rad, and efforts, N·m) stamped `stamp`
  /// (s) and moves the gait clock to it: the gait time, or nullopt when refused. A stamp earlier
  /// than the last step or more than max_stamp_step ahead is refused unless `any_jump` (a hold
  /// just ended) or after resync().
  std::optional<double> take_joint_state(double stamp, const double* positions, std::size_t n_positions,
                                         const double* efforts, std::size_t n_efforts, bool any_jump);
  /// The next joint state resumes the gait clock where it stopped (after an activation).
  void resync() { resync_ = true; }

  /// One control step at `gait_time` (s): a Traverse goal's command when one runs (taken as a
  /// cmd_vel is), the teleop's gait, the core, the calibration. kOk, or why the core refused it.
  StepStatus update(double gait_time, const double* positions, const double* efforts,
                    const std::optional<TeleopCommand>& goal_command = std::nullopt);

  /// What became of a teleop command: refused (why), or taken (and whether clamped to the limits).
  struct CommandTaken {
    std::string refused;  ///< "" when taken
    bool clamped = false;
  };
  /// A cmd_vel (or a joystick's, or a goal's): taken by the teleop (made on the first one from
  /// the running gait), or refused and counted. Clamps are counted (warning of them, at most once
  /// a second of wall time, is the caller's: the loop knows no clock).
  CommandTaken take_teleop_command(const TeleopCommand& command);
  /// Applies a gait (and strategy) after checking it whole: why not, or "" (nothing changed then).
  std::string apply_gait(std::optional<Strategy> strategy, const GaitParams& lateral, const GaitParams& dorsal);
  /// A GaitCommand: apply_gait, then the gait is the command's (teleop ends, no gait name).
  std::string apply_gait_command(std::optional<Strategy> strategy, const GaitParams& lateral, const GaitParams& dorsal);
  /// Live parameter changes (strategy, gait, the planes' gait fields) checked whole and applied
  /// as a GaitCommand would be: why not, or "".
  std::string apply_live_parameters(const std::map<std::string, runtime::ParameterValue>& changes);
  /// Hands the gait back from teleop; `by` is logged.
  void end_teleop(const std::string& by);

  DirectionalComplianceController& core() { return *core_; }
  const DirectionalComplianceController& core() const { return *core_; }
  /// The modes of the body regions, head to tail, as of the last step (Traverse's feedback).
  const std::vector<std::uint8_t>& region_modes(Plane plane);
  /// The gait's name in the gait library ("" when the planes are not a named gait).
  const std::string& gait_name() const { return gait_name_; }
  /// The teleop, from the first command taken to its end (nullptr otherwise).
  const Teleop* teleop() const { return teleop_.get(); }
  /// Gait time of the last step, s.
  double last_gait_time() const { return last_gait_time_; }
  /// Teleop commands refused, and taken clamped, since construction.
  std::uint32_t rejected_commands() const { return rejected_commands_; }
  std::uint32_t clamped_commands() const { return clamped_commands_; }
  /// Counts a command refused before it reached the loop (one the component will not hand over).
  void count_rejected_command(const std::string& why);

 private:
  void drive_teleop(double gait_time);
  void say(const std::function<void(const std::string&)>& f, const std::string& line) const {
    if (f) f(line);
  }

  Log log_;
  std::unique_ptr<DirectionalComplianceController> core_;
  StartupCalibration calibration_;
  std::string calibration_file_, calibration_source_;  // written after a startup calibration when set
  GaitLibrary gaits_;
  std::string gait_name_;
  TeleopParams teleop_params_;
  std::optional<NamedGait> sidewind_gait_, turn_gait_;
  std::unique_ptr<Teleop> teleop_;
  bool started_teleop_ = false;
  std::uint32_t rejected_commands_ = 0, clamped_commands_ = 0;
  // Gait clock: stamp minus the time spent inactive, so a re-activation resumes the phase.
  double max_stamp_step_ = 1.0;
  double gait_offset_ = 0.0, last_gait_time_ = 0.0;
  bool resync_ = true;
  Eigen::VectorXd angles_, torques_;                        // the step's inputs, sized once
  std::vector<std::uint8_t> lateral_modes_, dorsal_modes_;  // per region, sized once
};

}  // namespace snake_dc::controller
