#pragma once
/// The controller's parameters made into what runs: the core's parameters (validated), the
/// gait library and teleop mapping, and the friction calibration. The component and
/// snake_experiment's in-process trial build their controller through it (one way).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "snake_dc/controller/controller_settings.hpp"
#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/controller/gait_library_file.hpp"
#include "snake_dc/controller/joy_mapping_file.hpp"
#include "snake_dc/runtime/parameters.hpp"

namespace snake_dc::controller {

/// Everything the controller's parameters describe: the core's parameters, validated, and the
/// friction calibration (a "file" calibration is read here).
struct ControllerSetup {
  controller::ControllerParams params;
  std::string calibration_mode = "none";  ///< none | startup | file
  std::string calibration_file;           ///< as given (written after "startup" when set)
  double calibration_duration = 0.0;      ///< startup calibration, s of gait time
  double state_timeout = 0.1;             ///< no joint state this long -> holding, s (wall clock)
  double max_stamp_step = 1.0;            ///< largest forward jump of joint-state stamps taken, s
  double odometry_period = 0.02;          ///< s of stamp time between odom samples
  controller::OdometryParams odometry;    ///< the ground the odometry assumes
  controller::GaitLibrary gaits;          ///< gait_file's gaits
  std::string gait;                       ///< the named gait in params ("" none)
  controller::TeleopParams teleop;
  /// The gaits cmd_vel's linear.y and turn in place run (absent when planar).
  std::optional<controller::NamedGait> sidewind_gait, turn_gait;
  controller::JoyMapping joy;                        ///< joy_file's mapping
  controller::TraverseParams traverse;               ///< the Traverse action's
  double traverse_feedback_period = 0.1;             ///< s of stamp time
  double lateral_offset = 0.0, dorsal_offset = 0.0;  ///< read from the file for "file", rad
  /// Per-region offsets from the file (empty: the plane's offset for every region), rad.
  std::vector<double> lateral_region_offsets, dorsal_region_offsets;
};

/// Writes the core's friction offsets as a calibration file ("file" mode reads it back);
/// `source` is said in its comment line. Throws std::runtime_error naming the path on failure.
void write_friction_offsets(const std::string& path, const controller::DirectionalComplianceController& core,
                            const std::string& source);

/// Builds the setup (the component's and snake_experiment's one way). Throws std::runtime_error
/// listing every violated parameter ("parameter 'lateral.mass': ..."), or naming the calibration
/// file and what it should hold.
ControllerSetup controller_setup_from(const runtime::Parameters& p);

/// A core built from the setup: its parameters, and the file's friction offsets for "file".
std::unique_ptr<controller::DirectionalComplianceController> make_controller_core(const ControllerSetup& setup);

}  // namespace snake_dc::controller
