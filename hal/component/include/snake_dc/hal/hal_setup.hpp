#pragma once
/// The HAL's parameters made into what runs: the settings as the table read them and the module
/// calibration they name. The component and snake_experiment's in-process trial build their HAL
/// through it (one way), as the controller's controller_setup.hpp.

#include "snake_dc/hal/hal_settings.hpp"
#include "snake_dc/hal/module_calibration.hpp"
#include "snake_dc/runtime/parameters.hpp"

namespace snake_dc::hal {

/// Everything the HAL's parameters describe: the settings (each value said once, in the table)
/// and the calibration made of them.
struct HalSetup {
  HalSettings settings;          ///< the parameters as read (hal_settings.hpp's table)
  RobotCalibration calibration;  ///< calibration_file's modules, or the default SEA Snake's
};

/// Builds the setup from validated parameters. Throws CalibrationError for a bad calibration file.
HalSetup hal_setup_from(const runtime::Parameters& parameters);

}  // namespace snake_dc::hal
