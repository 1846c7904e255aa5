#include "snake_dc/launch/launch_spec.hpp"

#include <filesystem>
#include <map>

#include "snake_dc/launch/component_executables.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/parameters.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/yaml/yaml_reader.hpp"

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

std::optional<std::pair<std::string, std::string>> split_node_override(const std::string& text) {
  const auto colon = text.find(':');
  const auto assign = text.find(":=");
  // The first colon must end the node name, not be the one of ":=".
  if (colon == std::string::npos || assign == std::string::npos || assign == colon) return std::nullopt;
  return std::pair{text.substr(0, colon), text.substr(colon + 1)};
}

namespace {

using Reader = yaml::YamlReader<LaunchSpecError>;

NodeSpec read_node(const Reader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsMap()) r.fail(n, key, "expected a map {name, executable, params}");
  r.only(n, key, {"name", "executable", "params", "respawn", "respawn_delay", "nice"});
  NodeSpec node;
  node.line = n.Mark().line + 1;
  if (!n["name"]) r.fail(n, key + ".name", "required (the node name)");
  node.name = r.string(n["name"], key + ".name");
  if (!runtime::node_name_error(node.name).empty())
    r.fail(n["name"], key + ".name", "expected a ROS node name ([A-Za-z0-9_], no '/'), got '" + node.name + "'");
  if (!n["executable"]) r.fail(n, key + ".executable", "required (snake_sim, snake_hal or snake_controller)");
  node.executable = r.string(n["executable"], key + ".executable");
  if (find_component_executable(node.executable).empty())
    r.fail(n["executable"], key + ".executable",
           "no executable '" + node.executable + "' next to this program (" + runtime::executable_dir() + ")");
  if (n["respawn"]) node.respawn = r.boolean(n["respawn"], key + ".respawn");
  if (n["respawn_delay"]) node.respawn_delay = r.number(n["respawn_delay"], key + ".respawn_delay", 0, 3600);
  if (n["nice"]) node.nice = static_cast<int>(r.integer(n["nice"], key + ".nice", 0, 19));
  if (const auto params = n["params"]) {
    for (const auto& file : r.strings(params, key + ".params")) {
      const std::string found = runtime::find_config_file(file);
      if (found.empty()) r.fail(params, key + ".params", "parameter file '" + file + "' not found");
      const auto issues = runtime::parameter_file_issues(found);
      if (!issues.empty())
        r.fail(params, key + ".params", "parameter file '" + file + "' does not parse: " + issues.front().to_string());
      node.params.push_back(std::filesystem::absolute(found).string());
    }
  }
  return node;
}

}  // namespace

LaunchSpec load_launch_spec(const std::string& path) {
  const YAML::Node root = Reader::load(path, "launch file");
  const Reader r{path};
  const YAML::Node l = root.IsMap() ? root["launch"] : YAML::Node();
  if (!l || !l.IsMap()) throw LaunchSpecError(path + ": expected a top-level 'launch:' map");
  r.only(root, "", {"launch"});
  r.only(l, "launch", {"name", "namespace", "duration", "single_process", "output_dir", "plots", "nodes", "traverse"});
  LaunchSpec spec;
  if (l["name"]) spec.name = r.string(l["name"], "launch.name");
  if (l["namespace"]) {
    spec.ns = r.string(l["namespace"], "launch.namespace");
    if (!runtime::name_error(spec.ns).empty() || spec.ns.find('~') != std::string::npos)
      r.fail(l["namespace"], "launch.namespace", "expected a ROS namespace such as /snake, got '" + spec.ns + "'");
  }
  if (l["duration"]) spec.duration = r.number(l["duration"], "launch.duration", 0, 1e7);
  if (l["single_process"]) spec.single_process = r.boolean(l["single_process"], "launch.single_process");
  if (l["output_dir"]) spec.output_dir = r.string(l["output_dir"], "launch.output_dir");
  if (l["plots"]) spec.plots = r.boolean(l["plots"], "launch.plots");
  const YAML::Node nodes = l["nodes"];
  if (!nodes || !nodes.IsSequence() || nodes.size() == 0)
    throw LaunchSpecError(r.at(nodes ? nodes : l) + ": key 'launch.nodes': expected a list of at least one node");
  std::map<std::string, int> first_line;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string key = "launch.nodes[" + std::to_string(i) + "]";
    NodeSpec node = read_node(r, nodes[i], key);
    const auto [it, fresh] = first_line.emplace(node.name, node.line);
    if (!fresh)
      r.fail(nodes[i]["name"], key + ".name",
             "node name '" + node.name + "' used twice (first at line " + std::to_string(it->second) + ")");
    spec.nodes.push_back(std::move(node));
  }
  if (const YAML::Node t = l["traverse"]) {
    r.only(t, "launch.traverse", {"x", "y", "relative", "tolerance", "timeout"});
    TraverseGoalSpec g;
    if (t["x"]) g.x = r.number(t["x"], "launch.traverse.x", -1e4, 1e4);
    if (t["y"]) g.y = r.number(t["y"], "launch.traverse.y", -1e4, 1e4);
    if (t["relative"]) g.relative = r.boolean(t["relative"], "launch.traverse.relative");
    if (t["tolerance"]) g.tolerance = r.number(t["tolerance"], "launch.traverse.tolerance", 1e-3, 100);
    if (t["timeout"]) g.timeout = r.number(t["timeout"], "launch.traverse.timeout", 0, 1e7);
    if (!spec.node_running("snake_controller"))
      r.fail(t, "launch.traverse", "expected a node running snake_controller (it serves the Traverse action)");
    spec.traverse = g;
  }
  return spec;
}

}  // namespace snake_dc::launch
