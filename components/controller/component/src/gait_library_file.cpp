#include "snake_dc/controller/gait_library_file.hpp"

#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/yaml/yaml_reader.hpp"

namespace snake_dc::controller {

namespace {

using Reader = yaml::YamlReader<GaitFileError>;

controller::GaitParams read_plane(const Reader& r, const YAML::Node& node, const std::string& key) {
  if (!node.IsMap())
    r.fail(node, key, "expected a map of amplitude, spatial_frequency, temporal_frequency, offset, phase");
  r.only(node, key, {"amplitude", "spatial_frequency", "temporal_frequency", "offset", "phase"});
  auto need = [&](const char* name, double lo, double hi) {
    if (!node[name]) r.fail(node, key + "." + name, "is required");
    return r.number(node[name], key + "." + name, lo, hi);
  };
  auto optional = [&](const char* name, double lo, double hi) {
    return node[name] ? r.number(node[name], key + "." + name, lo, hi) : 0.0;
  };
  controller::GaitParams g;
  g.amplitude = need("amplitude", -1.5, 1.5);
  g.spatial_frequency = need("spatial_frequency", 1e-3, 100.0);
  g.temporal_frequency = need("temporal_frequency", -50.0, 50.0);
  g.offset = optional("offset", -1.5, 1.5);
  g.phase = optional("phase", -10.0, 10.0);
  return g;
}

}  // namespace

controller::GaitLibrary load_gait_library(const std::string& path) {
  const std::string found = runtime::find_config_file(path);
  const std::string file = found.empty() ? path : found;
  const YAML::Node root = Reader::load(file, "gait library");
  const Reader r{file};
  if (!root.IsMap()) r.fail(root, "gaits", "expected a map with key 'gaits'");
  r.only(root, "", {"gaits"});
  const YAML::Node gaits = root["gaits"];
  if (!gaits || !gaits.IsMap() || gaits.size() == 0)
    r.fail(gaits ? gaits : root, "gaits", "expected a map of named gaits");
  std::vector<controller::NamedGait> out;
  for (const auto& entry : gaits) {
    const std::string name = entry.first.as<std::string>();
    const std::string key = "gaits." + name;
    const YAML::Node g = entry.second;
    if (!g.IsMap()) r.fail(g, key, "expected a map with summary, lateral and dorsal");
    r.only(g, key, {"summary", "lateral", "dorsal"});
    controller::NamedGait gait;
    gait.name = name;
    gait.summary = g["summary"] ? r.string(g["summary"], key + ".summary") : "";
    if (!g["lateral"]) r.fail(g, key + ".lateral", "is required");
    gait.lateral = read_plane(r, g["lateral"], key + ".lateral");
    if (g["dorsal"]) {
      gait.dorsal = read_plane(r, g["dorsal"], key + ".dorsal");
    } else {
      gait.dorsal = gait.lateral;
      gait.dorsal.amplitude = gait.dorsal.offset = gait.dorsal.phase = 0.0;
    }
    out.push_back(gait);
  }
  return controller::GaitLibrary(std::move(out));
}

}  // namespace snake_dc::controller
