// Parameters::to_yaml: the values as a ROS 2 parameter file (`ros2 param dump`'s form).
#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "snake_dc/runtime/parameters.hpp"

namespace snake_dc::runtime {

namespace {

struct Tree {
  const ParameterValue* value = nullptr;
  std::map<std::string, Tree> children;
};

void emit_value(YAML::Emitter& out, const ParameterValue& value) {
  struct Visitor {
    YAML::Emitter& out;
    void operator()(bool v) const { out << v; }
    void operator()(std::int64_t v) const { out << v; }
    void operator()(double v) const { out << YAML::Precision(17) << v; }
    void operator()(const std::string& v) const { out << YAML::DoubleQuoted << v; }
    void operator()(const std::vector<double>& v) const {
      out << YAML::Flow << YAML::BeginSeq;
      for (double x : v) out << YAML::Precision(17) << x;
      out << YAML::EndSeq;
    }
    void operator()(const std::vector<std::string>& v) const {
      out << YAML::Flow << YAML::BeginSeq;
      for (const auto& x : v) out << YAML::DoubleQuoted << x;
      out << YAML::EndSeq;
    }
  };
  std::visit(Visitor{out}, value);
}

void emit_tree(YAML::Emitter& out, const Tree& tree) {
  out << YAML::BeginMap;
  for (const auto& [key, child] : tree.children) {
    out << YAML::Key << key << YAML::Value;
    if (child.value != nullptr)
      emit_value(out, *child.value);
    else
      emit_tree(out, child);
  }
  out << YAML::EndMap;
}

}  // namespace

std::string Parameters::to_yaml(const std::string& node_name) const {
  Tree root;
  for (const auto& [name, value] : values_) {
    Tree* node = &root;
    std::string part;
    std::istringstream in(name);
    while (std::getline(in, part, '.')) node = &node->children[part];
    node->value = &value;
  }
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << node_name << YAML::Value << YAML::BeginMap << YAML::Key << "ros__parameters"
      << YAML::Value;
  emit_tree(out, root);
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace snake_dc::runtime
