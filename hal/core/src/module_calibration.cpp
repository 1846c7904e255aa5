#include "snake_dc/hal/module_calibration.hpp"

#include "snake_dc/yaml/yaml_reader.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>

namespace snake_dc::hal {
namespace {

using Reader = yaml::YamlReader<CalibrationError>;

void apply(const Reader& r, const YAML::Node& map, const std::string& section, ModuleCalibration& m, bool is_module) {
  r.only(map, section,
         {"id", "order", "name", "direction", "zero_offset", "spring_stiffness", "torque_offset", "position_limits",
          "velocity_limit", "torque_limit"});
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    const std::string full = section + "." + key;
    const YAML::Node& v = entry.second;
    if ((key == "id" || key == "order" || key == "name") && !is_module)
      r.fail(entry.first, full, "belongs to a module, not to defaults");
    if (key == "id")
      m.id = static_cast<std::uint16_t>(r.integer(v, full, 0, 65535));
    else if (key == "order")
      m.order = static_cast<int>(r.integer(v, full, 0, 65535));
    else if (key == "name")
      m.joint_name = r.string(v, full);
    else if (key == "direction")
      m.direction = r.number(v, full, -1e3, 1e3);  // validate() says it must be +-1
    else if (key == "zero_offset")
      m.zero_offset = r.number(v, full, -10, 10);
    else if (key == "spring_stiffness")
      m.spring_stiffness = r.number(v, full, 0, 1e5);
    else if (key == "torque_offset")
      m.torque_offset = r.number(v, full, -1e3, 1e3);
    else if (key == "velocity_limit")
      m.velocity_limit = r.number(v, full, 0, 1e4);
    else if (key == "torque_limit")
      m.torque_limit = r.number(v, full, 0, 1e4);
    else if (key == "position_limits") {
      if (!v.IsSequence() || v.size() != 2) r.fail(v, full, "expected [min, max] in rad");
      m.position_min = r.number(v[0], full, -10, 10);
      m.position_max = r.number(v[1], full, -10, 10);
    }
  }
}

std::string default_name(int order) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "joint_%02d", order + 1);
  return buffer;
}

}  // namespace

std::vector<std::string> validate(const RobotCalibration& cal, const std::string& source) {
  std::vector<std::string> errors;
  std::map<std::uint16_t, int> ids;
  std::set<int> orders;
  const int n = static_cast<int>(cal.modules.size());
  if (n < 2) errors.push_back(source + ": expected at least 2 modules, got " + std::to_string(n));
  for (const auto& m : cal.modules) {
    const std::string who = source + ": module id " + std::to_string(m.id);
    if (++ids[m.id] == 2) errors.push_back(source + ": duplicate module id " + std::to_string(m.id));
    if (m.order < 0 || m.order >= n)
      errors.push_back(who + ": order " + std::to_string(m.order) + " outside [0, " + std::to_string(n - 1) + "]");
    else if (!orders.insert(m.order).second)
      errors.push_back(who + ": order " + std::to_string(m.order) + " used twice");
    if (m.direction != 1.0 && m.direction != -1.0) errors.push_back(who + ": direction must be 1 or -1");
    if (!(m.spring_stiffness > 0.0)) errors.push_back(who + ": spring_stiffness must be > 0 N·m/rad");
    if (!(m.position_min < m.position_max)) errors.push_back(who + ": position_limits must have min < max");
    if (!(m.velocity_limit > 0.0)) errors.push_back(who + ": velocity_limit must be > 0 rad/s");
    if (!(m.torque_limit > 0.0)) errors.push_back(who + ": torque_limit must be > 0 N·m");
  }
  return errors;
}

RobotCalibration load_calibration(const std::string& path) {
  const YAML::Node root = Reader::load(path, "calibration file");
  const Reader r{path};
  if (!root.IsMap() || !root["modules"] || !root["modules"].IsSequence())
    throw CalibrationError(path + ": expected a map with a 'modules' list");
  r.only(root, "calibration", {"defaults", "modules"});
  ModuleCalibration defaults;
  if (root["defaults"]) apply(r, root["defaults"], "defaults", defaults, false);
  RobotCalibration cal;
  int index = 0;
  for (const auto& node : root["modules"]) {
    const std::string section = "modules[" + std::to_string(index) + "]";
    if (!node.IsMap()) throw CalibrationError(r.at(node) + ": '" + section + "' must be a map");
    if (!node["id"]) throw CalibrationError(r.at(node) + ": module " + std::to_string(index) + " has no 'id'");
    ModuleCalibration m = defaults;
    m.order = index;
    apply(r, node, section, m, true);
    if (m.joint_name.empty()) m.joint_name = default_name(m.order);
    cal.modules.push_back(m);
    ++index;
  }
  const auto errors = validate(cal, path);
  if (!errors.empty()) {
    std::string text;
    for (const auto& e : errors) text += (text.empty() ? "" : "\n") + e;
    throw CalibrationError(text);
  }
  std::sort(cal.modules.begin(), cal.modules.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  return cal;
}

RobotCalibration default_calibration(int module_count) {
  RobotCalibration cal;
  for (int i = 0; i < module_count; ++i) {
    ModuleCalibration m;
    m.id = static_cast<std::uint16_t>(i + 1);
    m.order = i;
    m.joint_name = default_name(i);
    cal.modules.push_back(m);
  }
  return cal;
}

}  // namespace snake_dc::hal
