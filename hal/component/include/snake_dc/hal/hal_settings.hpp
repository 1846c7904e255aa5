#pragma once
/// The HAL's settings and the one table that declares them as ROS 2 parameters.

#include <string>
#include <string_view>

#include "snake_dc/hal/hal_core.hpp"
#include "snake_dc/hal/hebi_bus_settings.hpp"
#include "snake_dc/runtime/parameter_table.hpp"

namespace snake_dc::hal {

/// Which module bus the HAL opens: the DDS topics (the simulator, a bridge) or HEBI's C API.
enum class ModuleBusKind { kDds, kHebi };
inline std::string_view to_string(ModuleBusKind kind) { return kind == ModuleBusKind::kDds ? "dds" : "hebi"; }

/// Everything the HAL's parameters set.
struct HalSettings {
  std::string calibration_file;             ///< module calibration YAML (empty: default SEA snake)
  int module_count = 16;                    ///< modules when no calibration file is given
  HalParams core;                           ///< timeouts, safe mode, velocity filter
  double configure_timeout = 2.0;           ///< how long configure waits for the modules, s
  ModuleBusKind bus = ModuleBusKind::kDds;  ///< which module bus
  HebiBusSettings hebi;                     ///< the HEBI bus's group and rates (bus: hebi)
};

/// Name, member, description (units), range and liveness of every HAL parameter.
const runtime::ParameterTable<HalSettings>& hal_parameter_table();

/// The HAL's parameter declarations (the table's).
runtime::ParameterDeclarations declare_hal_parameters();

}  // namespace snake_dc::hal
