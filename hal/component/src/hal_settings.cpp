#include "snake_dc/hal/hal_settings.hpp"

namespace snake_dc::hal {

namespace {

using runtime::member;
// Short names for the rows' member paths.
using S = HalSettings;
using Core = HalParams;
using Hebi = HebiBusSettings;

runtime::ParameterTable<HalSettings> make_table() {
  runtime::ParameterTable<HalSettings> t;
  t.add("calibration_file", member(&S::calibration_file),
        "module calibration YAML; empty: default SEA snake of module_count modules");
  t.add("module_count", member(&S::module_count), "modules when no calibration file is given").range(2.0, 256.0);
  t.add("module_timeout", member(&S::core, &Core::module_timeout),
        "no module feedback for this long is a fault, s (wall clock)")
      .range(0.001, 60.0);
  t.add("command_lifetime", member(&S::core, &Core::command_lifetime),
        "feedback unanswered by the controller this long gets a hold, s")
      .range(0.001, 60.0);
  t.add("configure_timeout", member(&S::configure_timeout), "how long configure waits for the modules to answer, s")
      .range(0.01, 600.0);
  t.add_enum("safe_mode", member(&S::core, &Core::safe_mode), "what the modules do while inactive and after a fault",
             std::vector<modules::ModuleMode>{modules::ModuleMode::kHold, modules::ModuleMode::kLimp});
  t.add("velocity_cutoff", member(&S::core, &Core::velocity_cutoff_hz),
        "joint velocity low-pass cutoff, Hz (0: unfiltered)")
      .range(0.0, 10000.0);
  t.add("imu_calibration_frames", member(&S::core, &Core::imu_calibration_frames),
        "feedback frames at rest (before activation) whose mean gyro reading is each gyro's offset (0: none)")
      .range(0.0, 100000.0);
  t.add_enum("bus", member(&S::bus),
             "the module bus: dds (module_feedback / module_commands topics: the simulator, a bridge) or hebi "
             "(HEBI's C API: real modules, or HEBI's imitation group)",
             std::vector<ModuleBusKind>{ModuleBusKind::kDds, ModuleBusKind::kHebi});
  t.add("hebi.imitation", member(&S::hebi, &Hebi::imitation),
        "bus hebi: HEBI's imitation group of module_count modules (commands come back as feedback), no lookup");
  t.add("hebi.family", member(&S::hebi, &Hebi::family),
        "bus hebi: the modules' family as HEBI's tools show it ('*': any family)");
  t.add("hebi.names", member(&S::hebi, &Hebi::names),
        "bus hebi: the modules' names head to tail, one per calibrated module (they fix the module order)");
  t.add("hebi.lookup_timeout", member(&S::hebi, &Hebi::lookup_timeout),
        "bus hebi: how long configure looks for every named module, s")
      .range(0.05, 600.0);
  t.add("hebi.feedback_frequency", member(&S::hebi, &Hebi::feedback_frequency),
        "bus hebi: the group's feedback rate, Hz (set on the group and read back)")
      .range(1.0, 1000.0);
  t.add("hebi.command_lifetime", member(&S::hebi, &Hebi::command_lifetime),
        "bus hebi: the modules stop by themselves this long after the last command, s (HEBI's default 0.25)")
      .range(0.001, 60.0);
  return t;
}

}  // namespace

const runtime::ParameterTable<HalSettings>& hal_parameter_table() {
  static const auto table = make_table();
  return table;
}

runtime::ParameterDeclarations declare_hal_parameters() { return hal_parameter_table().declarations(); }

}  // namespace snake_dc::hal
