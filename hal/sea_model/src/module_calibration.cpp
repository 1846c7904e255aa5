#include "snake_dc/hal/module_calibration.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <algorithm>
#include <set>

namespace snake_dc::hal {
namespace {

std::string where(const std::string& path, const YAML::Node& node) {
  const int line = node.Mark().line;
  return path + (line >= 0 ? ":" + std::to_string(line + 1) : "");
}

double read_double(const std::string& path, const YAML::Node& node, const std::string& key) {
  try {
    const double v = node.as<double>();
    if (std::isfinite(v)) return v;
  } catch (const YAML::Exception&) {
  }
  throw CalibrationError(where(path, node) + ": key '" + key + "': expected a finite number, got '" +
                         (node.IsScalar() ? node.Scalar() : std::string("a non-scalar")) + "'");
}

void apply(const std::string& path, const YAML::Node& map, ModuleCalibration& m, bool is_module) {
  static const std::set<std::string> known = {"id", "order", "name", "direction", "zero_offset",
                                              "spring_stiffness", "torque_offset",
                                              "position_limits", "velocity_limit", "torque_limit"};
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    const YAML::Node& v = entry.second;
    if (!known.count(key))
      throw CalibrationError(where(path, entry.first) + ": unknown key '" + key + "' (expected one of id, order, name, direction, zero_offset, spring_stiffness, torque_offset, position_limits, velocity_limit, torque_limit)");
    if ((key == "id" || key == "order" || key == "name") && !is_module)
      throw CalibrationError(where(path, entry.first) + ": key '" + key + "' belongs to a module, not to defaults");
    if (key == "id") {
      const double d = read_double(path, v, key);
      if (d < 0 || d > 65535 || d != std::floor(d))
        throw CalibrationError(where(path, v) + ": key 'id': expected an integer in [0, 65535], got '" + v.Scalar() + "'");
      m.id = static_cast<std::uint16_t>(d);
    } else if (key == "order") {
      const double d = read_double(path, v, key);
      if (d < 0 || d != std::floor(d))
        throw CalibrationError(where(path, v) + ": key 'order': expected an integer >= 0, got '" + v.Scalar() + "'");
      m.order = static_cast<int>(d);
    } else if (key == "name") {
      m.joint_name = v.Scalar();
    } else if (key == "direction") {
      m.direction = read_double(path, v, key);
    } else if (key == "zero_offset") {
      m.zero_offset = read_double(path, v, key);
    } else if (key == "spring_stiffness") {
      m.spring_stiffness = read_double(path, v, key);
    } else if (key == "torque_offset") {
      m.torque_offset = read_double(path, v, key);
    } else if (key == "velocity_limit") {
      m.velocity_limit = read_double(path, v, key);
    } else if (key == "torque_limit") {
      m.torque_limit = read_double(path, v, key);
    } else if (key == "position_limits") {
      if (!v.IsSequence() || v.size() != 2)
        throw CalibrationError(where(path, v) + ": key 'position_limits': expected [min, max] in rad");
      m.position_min = read_double(path, v[0], key);
      m.position_max = read_double(path, v[1], key);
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
    if (m.direction != 1.0 && m.direction != -1.0)
      errors.push_back(who + ": direction must be 1 or -1");
    if (!(m.spring_stiffness > 0.0)) errors.push_back(who + ": spring_stiffness must be > 0 N·m/rad");
    if (!(m.position_min < m.position_max)) errors.push_back(who + ": position_limits must have min < max");
    if (!(m.velocity_limit > 0.0)) errors.push_back(who + ": velocity_limit must be > 0 rad/s");
    if (!(m.torque_limit > 0.0)) errors.push_back(who + ": torque_limit must be > 0 N·m");
  }
  return errors;
}

RobotCalibration load_calibration(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw CalibrationError(path + ": cannot open calibration file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw CalibrationError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
  if (!root.IsMap() || !root["modules"] || !root["modules"].IsSequence())
    throw CalibrationError(path + ": expected a map with a 'modules' list");
  ModuleCalibration defaults;
  if (root["defaults"]) {
    if (!root["defaults"].IsMap()) throw CalibrationError(where(path, root["defaults"]) + ": 'defaults' must be a map");
    apply(path, root["defaults"], defaults, false);
  }
  RobotCalibration cal;
  int index = 0;
  for (const auto& node : root["modules"]) {
    if (!node.IsMap()) throw CalibrationError(where(path, node) + ": each module must be a map");
    if (!node["id"]) throw CalibrationError(where(path, node) + ": module " + std::to_string(index) + " has no 'id'");
    ModuleCalibration m = defaults;
    m.order = index;
    apply(path, node, m, true);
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
  std::sort(cal.modules.begin(), cal.modules.end(),
            [](const auto& a, const auto& b) { return a.order < b.order; });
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
