#include "snake_dc/launch/launch_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "snake_dc/runtime/config_files.hpp"

namespace snake_dc::launch {

const NodeSpec* LaunchSpec::node_running(const std::string& executable) const {
  for (const auto& n : nodes)
    if (n.executable == executable) return &n;
  return nullptr;
}

const NodeSpec* LaunchSpec::node_named(const std::string& node_name) const {
  for (const auto& n : nodes)
    if (n.name == node_name) return &n;
  return nullptr;
}

LaunchSpec load_launch_spec(const std::string& path) {
  LaunchSpec spec;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw LaunchSpecError(path + ": " + e.what());
  }
  const YAML::Node l = root["launch"];
  if (!l || !l.IsMap()) throw LaunchSpecError(path + ": expected a top-level 'launch:' map");
  try {
    if (l["name"]) spec.name = l["name"].as<std::string>();
    if (l["namespace"]) spec.ns = l["namespace"].as<std::string>();
    if (l["duration"]) spec.duration = l["duration"].as<double>();
    if (l["single_process"]) spec.single_process = l["single_process"].as<bool>();
    if (l["output_dir"]) spec.output_dir = l["output_dir"].as<std::string>();
    if (l["plots"]) spec.plots = l["plots"].as<bool>();
    for (const auto& n : l["nodes"]) {
      NodeSpec node;
      node.name = n["name"].as<std::string>();
      node.executable = n["executable"].as<std::string>();
      for (const auto& p : n["params"]) {
        const std::string found = runtime::find_config_file(p.as<std::string>());
        if (found.empty())
          throw LaunchSpecError(path + ": node '" + node.name + "': parameter file '" + p.as<std::string>() + "' not found");
        node.params.push_back(std::filesystem::absolute(found).string());
      }
      spec.nodes.push_back(node);
    }
  } catch (const YAML::Exception& e) {
    throw LaunchSpecError(path + ": " + e.what());
  }
  if (spec.nodes.empty()) throw LaunchSpecError(path + ": 'launch.nodes' is empty");
  return spec;
}

}  // namespace snake_dc::launch
