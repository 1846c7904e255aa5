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

/// Everything the controller's parameters describe: the settings as the table read them (each
/// value said once, there), and what is made of them: the core's parameters with the named gait
/// applied and validated, the gait library and joystick mapping loaded, the friction calibration
/// (a "file" calibration is read here).
struct ControllerSetup {
  ControllerSettings settings;          ///< the parameters as read (controller_settings.hpp's table)
  controller::ControllerParams params;  ///< settings.core with the named gait, validated
  double calibration_duration = 0.0;    ///< startup calibration, s of gait time (0 unless "startup")
  controller::GaitLibrary gaits;        ///< gait_file's gaits
  /// The gaits cmd_vel's linear.y and turn in place run (absent when planar).
  std::optional<controller::NamedGait> sidewind_gait, turn_gait;
  controller::JoyMapping joy;                        ///< joy_file's mapping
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
