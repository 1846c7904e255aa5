#include "snake_dc/controller/joy_mapping_file.hpp"

#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/yaml/yaml_reader.hpp"

namespace snake_dc::controller {

controller::JoyMapping load_joy_mapping(const std::string& path) {
  using Reader = yaml::YamlReader<GaitFileError>;
  const std::string found = runtime::find_config_file(path);
  const std::string file = found.empty() ? path : found;
  const YAML::Node root = Reader::load(file, "joystick mapping");
  const Reader r{file};
  if (!root.IsMap() || !root["joy"]) r.fail(root, "joy", "expected a map with key 'joy'");
  r.only(root, "", {"joy"});
  const YAML::Node joy = root["joy"];
  r.only(joy, "joy", {"enable_button", "linear_x", "linear_y", "angular_z"});
  controller::JoyMapping m;
  m.axis_linear_x = m.axis_linear_y = m.axis_angular_z = -1;
  if (!joy["enable_button"]) r.fail(joy, "joy.enable_button", "is required (the button held to drive)");
  m.enable_button = static_cast<int>(r.integer(joy["enable_button"], "joy.enable_button", 0, 63));
  auto axis = [&](const char* name, int& index, double& scale) {
    const YAML::Node a = joy[name];
    if (!a) return;
    const std::string key = std::string("joy.") + name;
    r.only(a, key, {"axis", "scale"});
    if (!a["axis"]) r.fail(a, key + ".axis", "is required (the axis index)");
    index = static_cast<int>(r.integer(a["axis"], key + ".axis", 0, 63));
    scale = a["scale"] ? r.number(a["scale"], key + ".scale", -10.0, 10.0) : 1.0;
  };
  axis("linear_x", m.axis_linear_x, m.scale_linear_x);
  axis("linear_y", m.axis_linear_y, m.scale_linear_y);
  axis("angular_z", m.axis_angular_z, m.scale_angular_z);
  return m;
}

}  // namespace snake_dc::controller
