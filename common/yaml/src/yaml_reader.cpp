#include "snake_dc/yaml/yaml_reader.hpp"

#include <fstream>
#include <map>

namespace snake_dc::yaml {

YamlFileError::YamlFileError(std::string file_, int line_, std::string detail_)
    : std::runtime_error(file_ + (line_ > 0 ? ":" + std::to_string(line_) : "") + ": " + detail_),
      file(std::move(file_)),
      line(line_),
      detail(std::move(detail_)) {}

namespace {

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

std::string duplicate_under(const YAML::Node& node, const std::string& prefix, int& line) {
  if (node.IsMap()) {
    std::map<std::string, int> first_line;
    for (const auto& e : node) {
      const std::string key = e.first.IsScalar() ? e.first.Scalar() : "?";
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      const auto [it, fresh] = first_line.emplace(key, line_of(e.first));
      if (!fresh) {
        line = line_of(e.first);
        return "duplicate key '" + path + "' (first at line " + std::to_string(it->second) + ")";
      }
      if (auto found = duplicate_under(e.second, path, line); !found.empty()) return found;
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      if (auto found = duplicate_under(node[i], prefix + "[" + std::to_string(i) + "]", line); !found.empty())
        return found;
  }
  return "";
}

}  // namespace

std::string find_duplicate_key(const YAML::Node& node, int& line) { return duplicate_under(node, "", line); }

YAML::Node load_file(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw YamlFileError(path, 0, "cannot open " + what);
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::ParserException& e) {
    throw YamlFileError(path, e.mark.line + 1, "YAML syntax error: " + e.msg);
  }
  int line = 0;
  if (const std::string duplicate = find_duplicate_key(root, line); !duplicate.empty())
    throw YamlFileError(path, line, duplicate);
  return root;
}

std::string location(const std::string& path, const YAML::Node& node) {
  const int line = line_of(node);
  return path + (line > 0 ? ":" + std::to_string(line) : "");
}

}  // namespace snake_dc::yaml
