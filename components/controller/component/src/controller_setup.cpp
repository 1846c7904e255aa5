#include "snake_dc/controller/controller_setup.hpp"

#include <fstream>
#include <stdexcept>

#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/yaml/yaml_reader.hpp"

namespace snake_dc::controller {

using namespace snake_dc::runtime;
using controller::Plane;

ControllerSetup controller_setup_from(const Parameters& p) {
  ControllerSetup setup;
  setup.settings = controller_settings_from(p);
  const ControllerSettings& settings = setup.settings;
  setup.params = settings.core;
  setup.gaits = load_gait_library(settings.gait_file);
  if (!settings.gait.empty()) {
    const controller::NamedGait* gait = setup.gaits.find(settings.gait);
    if (!gait)
      throw std::runtime_error("parameter 'gait': unknown gait '" + settings.gait + "' (known: " + setup.gaits.names() +
                               ")");
    if (const std::string why = controller::why_not_runnable(*gait, setup.params); !why.empty())
      throw std::runtime_error("parameter 'gait': " + why);
    setup.params = controller::with_gait(setup.params, *gait);
  }
  if (!setup.params.planar) {
    const auto teleop_gait = [&](const std::string& name, const char* parameter) {
      const controller::NamedGait* gait = setup.gaits.find(name);
      if (!gait)
        throw std::runtime_error(std::string("parameter '") + parameter + "': unknown gait '" + name +
                                 "' (known: " + setup.gaits.names() + ")");
      if (const std::string why = controller::why_not_runnable(*gait, setup.params); !why.empty())
        throw std::runtime_error(std::string("parameter '") + parameter + "': " + why);
      return *gait;
    };
    setup.sidewind_gait = teleop_gait(settings.sidewind_gait, "teleop.sidewind_gait");
    setup.turn_gait = teleop_gait(settings.turn_gait, "teleop.turn_gait");
  }
  setup.joy = load_joy_mapping(settings.joy_file);
  const auto errors = controller::validate(setup.params);
  if (!errors.empty()) {
    std::string text;
    for (const auto& e : errors) text += (text.empty() ? "" : "\n") + ("parameter '" + e.parameter + "': " + e.message);
    throw std::runtime_error(text);
  }
  if (settings.friction_calibration == "startup")
    setup.calibration_duration = settings.calibration_cycles * 2.0 * M_PI /
                                 std::max(1e-6, std::abs(setup.params.lateral.gait.temporal_frequency));
  if (settings.friction_calibration == "file") {
    const std::string path = find_config_file(settings.calibration_file);
    if (path.empty())
      throw std::runtime_error("parameter 'calibration_file': no such file '" + settings.calibration_file +
                               "' (expected 'lateral: <rad>', optional 'dorsal: <rad>' and "
                               "'lateral_regions'/'dorsal_regions': [<rad> per region])");
    using Reader = yaml::YamlReader<std::runtime_error>;
    const YAML::Node root = Reader::load(path, "friction offsets file");
    const Reader r{path};
    r.only(root, "friction offsets", {"lateral", "dorsal", "lateral_regions", "dorsal_regions"});
    if (!root["lateral"]) throw std::runtime_error(path + ": key 'lateral' is required (the lateral offset, rad)");
    setup.lateral_offset = r.number(root["lateral"], "lateral", -10, 10);
    if (root["dorsal"]) setup.dorsal_offset = r.number(root["dorsal"], "dorsal", -10, 10);
    const auto regions = [&](const char* key, std::vector<double>& out) {
      const YAML::Node list = root[key];
      if (!list) return;
      if (!list.IsSequence()) r.fail(list, key, "expected a list of offsets (rad), one per region");
      if (static_cast<int>(list.size()) != setup.params.region_count)
        r.fail(list, key,
               "expected " + std::to_string(setup.params.region_count) + " offsets (region_count), got " +
                   std::to_string(list.size()));
      out.clear();
      for (const auto& v : list) out.push_back(r.number(v, key, -10, 10));
    };
    regions("lateral_regions", setup.lateral_region_offsets);
    regions("dorsal_regions", setup.dorsal_region_offsets);
  }
  return setup;
}

void write_friction_offsets(const std::string& path, const controller::DirectionalComplianceController& core,
                            const std::string& source) {
  std::ofstream out(path);
  out.precision(17);
  out << "# friction offsets measured by " << source << " (rad)\n";
  for (Plane plane : {Plane::kLateral, Plane::kDorsal}) {
    const std::string name(controller::to_string(plane));
    out << name << ": " << core.friction_offset(plane) << "\n" << name << "_regions: [";
    for (int r = 0; r < core.region_count(); ++r) out << (r ? ", " : "") << core.region(plane, r).friction_offset;
    out << "]\n";
  }
  if (!out) throw std::runtime_error("cannot write friction offsets to '" + path + "'");
}

std::unique_ptr<controller::DirectionalComplianceController> make_controller_core(const ControllerSetup& setup) {
  auto core = std::make_unique<controller::DirectionalComplianceController>(setup.params);
  if (setup.settings.friction_calibration == "file") {
    core->set_friction_offset(Plane::kLateral, setup.lateral_offset);
    core->set_friction_offset(Plane::kDorsal, setup.dorsal_offset);
    for (std::size_t r = 0; r < setup.lateral_region_offsets.size(); ++r)
      core->set_region_friction_offset(Plane::kLateral, static_cast<int>(r), setup.lateral_region_offsets[r]);
    for (std::size_t r = 0; r < setup.dorsal_region_offsets.size(); ++r)
      core->set_region_friction_offset(Plane::kDorsal, static_cast<int>(r), setup.dorsal_region_offsets[r]);
  }
  return core;
}

}  // namespace snake_dc::controller
