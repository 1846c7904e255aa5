#include "snake_dc/hal/hal_setup.hpp"

#include "snake_dc/runtime/config_files.hpp"

namespace snake_dc::hal {

HalSetup hal_setup_from(const runtime::Parameters& p) {
  HalSetup setup;
  setup.settings = hal_parameter_table().read(p);
  const std::string& file = setup.settings.calibration_file;
  // Found like every other config file (the run folder, then the installed config/).
  const std::string found = file.empty() ? "" : runtime::find_config_file(file);
  setup.calibration =
      file.empty() ? default_calibration(setup.settings.module_count) : load_calibration(found.empty() ? file : found);
  return setup;
}

}  // namespace snake_dc::hal
