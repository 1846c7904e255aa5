#include "snake_dc/runtime/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <sstream>
#include "snake_dc/yaml/yaml_reader.hpp"

namespace snake_dc::runtime {

std::string to_string(ParameterType type) {
  switch (type) {
    case ParameterType::kBool:
      return "bool";
    case ParameterType::kInteger:
      return "integer";
    case ParameterType::kDouble:
      return "double";
    case ParameterType::kString:
      return "string";
    case ParameterType::kDoubleArray:
      return "double array";
    case ParameterType::kStringArray:
      return "string array";
  }
  return "?";
}

namespace {

std::string number_text(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  std::string s = out.str();
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

std::string to_string(const ParameterValue& value) {
  struct Visitor {
    std::string operator()(bool v) const { return v ? "true" : "false"; }
    std::string operator()(std::int64_t v) const { return std::to_string(v); }
    std::string operator()(double v) const { return number_text(v); }
    std::string operator()(const std::string& v) const { return v; }
    std::string operator()(const std::vector<double>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + number_text(v[i]);
      return s + "]";
    }
    std::string operator()(const std::vector<std::string>& v) const {
      std::string s = "[";
      for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", \"" : "\"") + v[i] + "\"";
      return s + "]";
    }
  };
  return std::visit(Visitor{}, value);
}

std::string ParameterIssue::to_string() const {
  std::string text = source;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!key.empty()) text += "parameter '" + key + "': ";
  return text + message;
}

namespace {

std::string join_issues(const std::vector<ParameterIssue>& issues) {
  std::string text;
  for (const auto& i : issues) text += (text.empty() ? "" : "\n") + i.to_string();
  return text;
}

struct Context {
  const ParameterDeclarations& declarations;
  std::vector<ParameterIssue>& issues;
  std::vector<ParameterIssue>& warnings;
  std::map<std::string, ParameterValue>& values;
  std::map<std::string, bool>& given;
};

std::string expectation(const ParameterDescriptor& d) {
  std::string text = "expected " + std::string(d.type == ParameterType::kInteger ? "an " : "a ") + to_string(d.type);
  if (!d.choices.empty()) {
    text += " in {";
    for (std::size_t i = 0; i < d.choices.size(); ++i) text += (i ? ", " : "") + d.choices[i];
    text += "}";
  }
  if (d.min && d.max) {
    text += " in [" + number_text(*d.min) + ", " + number_text(*d.max) + "]";
  } else if (d.min) {
    text += " >= " + number_text(*d.min);
  } else if (d.max) {
    text += " <= " + number_text(*d.max);
  }
  return text;
}

std::optional<bool> parse_bool(const std::string& s) {
  if (s == "true" || s == "True" || s == "TRUE") return true;
  if (s == "false" || s == "False" || s == "FALSE") return false;
  return std::nullopt;
}

std::optional<std::int64_t> parse_int(const std::string& s) {
  if (s.empty()) return std::nullopt;
  std::size_t used = 0;
  try {
    const long long v = std::stoll(s, &used, 10);
    if (used == s.size()) return static_cast<std::int64_t>(v);
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

std::optional<double> parse_double(const std::string& s) {
  if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::nan("");
  if (s == ".inf" || s == ".Inf" || s == "+.inf") return INFINITY;
  if (s == "-.inf" || s == "-.Inf") return -INFINITY;
  if (s.empty()) return std::nullopt;
  std::size_t used = 0;
  try {
    const double v = std::stod(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

// Converts one YAML node to the declared type; nullopt with `why` set when it does not fit.
std::optional<ParameterValue> convert(const ParameterDescriptor& d, const YAML::Node& node, std::string& why) {
  auto got = [&]() -> std::string {
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a map";
    return "nothing";
  };
  const bool quoted = node.IsScalar() && node.Tag() == "!";
  auto in_range = [&](double v) { return !(d.min && !(v >= *d.min)) && !(d.max && !(v <= *d.max)); };
  switch (d.type) {
    case ParameterType::kBool:
      if (node.IsScalar() && !quoted)
        if (auto v = parse_bool(node.Scalar())) return *v;
      break;
    case ParameterType::kInteger:
      if (node.IsScalar() && !quoted)
        if (auto v = parse_int(node.Scalar()); v && in_range(static_cast<double>(*v))) return *v;
      break;
    case ParameterType::kDouble:
      // Integers are accepted for doubles ("stiffness: 5"), unlike rclcpp, which refuses them.
      if (node.IsScalar() && !quoted)
        if (auto v = parse_double(node.Scalar()); v && std::isfinite(*v) && in_range(*v)) return *v;
      break;
    case ParameterType::kString:
      if (node.IsScalar()) {
        const std::string& s = node.Scalar();
        if (d.choices.empty()) return s;
        for (const auto& c : d.choices)
          if (c == s) return s;
      }
      break;
    case ParameterType::kDoubleArray:
      if (node.IsSequence()) {
        std::vector<double> out;
        for (const auto& item : node) {
          auto v = item.IsScalar() ? parse_double(item.Scalar()) : std::nullopt;
          if (!v || !std::isfinite(*v) || !in_range(*v)) {
            why = expectation(d) + ", got element '" + (item.IsScalar() ? item.Scalar() : "?") + "'";
            return std::nullopt;
          }
          out.push_back(*v);
        }
        return out;
      }
      break;
    case ParameterType::kStringArray:
      if (node.IsSequence()) {
        std::vector<std::string> out;
        for (const auto& item : node) {
          if (!item.IsScalar()) {
            why = expectation(d) + ", got a nested element";
            return std::nullopt;
          }
          out.push_back(item.Scalar());
        }
        return out;
      }
      break;
  }
  why = expectation(d) + ", got " + got();
  return std::nullopt;
}

}  // namespace

std::string value_error(const ParameterDescriptor& d, const ParameterValue& value) {
  auto in_range = [&](double v) {
    return std::isfinite(v) && !(d.min && !(v >= *d.min)) && !(d.max && !(v <= *d.max));
  };
  const std::string got = to_string(value);
  const bool type_ok = std::visit(
      [&](const auto& v) {
        using V = std::decay_t<decltype(v)>;
        switch (d.type) {
          case ParameterType::kBool:
            return std::is_same_v<V, bool>;
          case ParameterType::kInteger:
            return std::is_same_v<V, std::int64_t>;
          case ParameterType::kDouble:
            return std::is_same_v<V, double> || std::is_same_v<V, std::int64_t>;
          case ParameterType::kString:
            return std::is_same_v<V, std::string>;
          case ParameterType::kDoubleArray:
            return std::is_same_v<V, std::vector<double>>;
          case ParameterType::kStringArray:
            return std::is_same_v<V, std::vector<std::string>>;
        }
        return false;
      },
      value);
  bool ok = type_ok;
  if (ok) {
    if (const auto* i = std::get_if<std::int64_t>(&value)) ok = in_range(static_cast<double>(*i));
    if (const auto* x = std::get_if<double>(&value)) ok = in_range(*x);
    if (const auto* a = std::get_if<std::vector<double>>(&value))
      for (double x : *a) ok = ok && in_range(x);
    if (const auto* str = std::get_if<std::string>(&value); str && !d.choices.empty())
      ok = std::find(d.choices.begin(), d.choices.end(), *str) != d.choices.end();
  }
  return ok ? std::string() : expectation(d) + ", got " + got;
}

namespace {

void apply(Context& ctx, const std::string& source, const std::string& key, const YAML::Node& node,
           bool has_lines = true) {
  const int line = has_lines && node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
  const ParameterDescriptor* d = ctx.declarations.find(key);
  if (d == nullptr) {
    ctx.issues.push_back({source, line, key, "unknown parameter (not declared by this node)"});
    return;
  }
  std::string why;
  if (auto value = convert(*d, node, why)) {
    ctx.values[key] = std::move(*value);
    ctx.given[key] = true;
  } else {
    ctx.issues.push_back({source, line, key, why});
  }
}

void apply_map(Context& ctx, const std::string& source, const std::string& prefix, const YAML::Node& map) {
  for (const auto& entry : map) {
    const std::string key = prefix.empty() ? entry.first.Scalar() : prefix + "." + entry.first.Scalar();
    if (entry.second.IsMap()) {
      apply_map(ctx, source, key, entry.second);
    } else {
      apply(ctx, source, key, entry.second);
    }
  }
}

bool node_matches(const std::string& key, const std::string& node_fqn) {
  if (key == "/**" || key == node_fqn) return true;
  const auto slash = node_fqn.rfind('/');
  const std::string name = slash == std::string::npos ? node_fqn : node_fqn.substr(slash + 1);
  if (key == name) return true;
  // "/ns/**" applies to every node under /ns.
  if (key.size() > 3 && key.compare(key.size() - 3, 3, "/**") == 0)
    return node_fqn.rfind(key.substr(0, key.size() - 2), 0) == 0;
  return false;
}

// Reads a parameter file and checks its shape (a map of node sections, each holding only a
// 'ros__parameters' map); calls `visit(section, params)` for every well-formed section.
void for_each_section(const std::string& path, std::vector<ParameterIssue>& issues,
                      const std::function<void(const std::string&, const YAML::Node&)>& visit) {
  YAML::Node root;
  try {
    root = yaml::load_file(path, "parameter file (does it exist and is it readable?)");
  } catch (const yaml::YamlFileError& e) {
    issues.push_back({path, e.line, "", e.detail});
    return;
  }
  if (!root.IsMap()) {
    if (!root.IsNull()) issues.push_back({path, 1, "", "expected a map of node names to 'ros__parameters'"});
    return;
  }
  for (const auto& entry : root) {
    const std::string section = entry.first.Scalar();
    const YAML::Node params = entry.second.IsMap() ? entry.second["ros__parameters"] : YAML::Node();
    if (!params) {
      issues.push_back({path, entry.first.Mark().line + 1, "", "expected 'ros__parameters:' under '" + section + "'"});
      continue;
    }
    for (const auto& key : entry.second)
      if (key.first.Scalar() != "ros__parameters")
        issues.push_back(
            {path, key.first.Mark().line + 1, "",
             "unknown key '" + key.first.Scalar() + "' under '" + section + "' (expected only 'ros__parameters')"});
    if (!params.IsMap()) {
      if (!params.IsNull()) issues.push_back({path, params.Mark().line + 1, "", "'ros__parameters' must be a map"});
      continue;
    }
    visit(section, params);
  }
}

void read_file(Context& ctx, const std::string& path, const std::string& node_fqn) {
  bool matched = false;
  const std::size_t issues_before = ctx.issues.size();
  for_each_section(path, ctx.issues, [&](const std::string& section, const YAML::Node& params) {
    if (!node_matches(section, node_fqn)) return;
    matched = true;
    apply_map(ctx, path, "", params);
  });
  if (!matched && ctx.issues.size() == issues_before) {
    const std::string name = node_fqn.substr(node_fqn.rfind('/') + 1);
    ctx.warnings.push_back({path, 0, "",
                            "no section for node '" + node_fqn + "' (expected '/**:', '" + node_fqn + ":' or '" + name +
                                ":'), so the file sets nothing for it"});
  }
}

void apply_override(Context& ctx, const std::string& text) {
  const std::string source = "<command line>";
  const auto sep = text.find(":=");
  if (sep == std::string::npos || sep == 0) {
    ctx.issues.push_back({source, 0, "", "override '" + text + "': expected key:=value"});
    return;
  }
  const std::string key = text.substr(0, sep);
  YAML::Node value;
  try {
    value = YAML::Load(text.substr(sep + 2));
  } catch (const YAML::ParserException& e) {
    ctx.issues.push_back({source, 0, key, "value is not valid YAML: " + e.msg});
    return;
  }
  apply(ctx, source, key, value, false);
}

void fill_defaults(Context& ctx) {
  for (const auto& [name, d] : ctx.declarations.all()) {
    if (ctx.values.count(name)) continue;
    if (d.default_value) {
      ctx.values[name] = *d.default_value;
    } else {
      ctx.issues.push_back(
          {"<parameters>", 0, name, "required parameter is missing (" + expectation(d) + ": " + d.description + ")"});
    }
  }
}

}  // namespace

std::vector<ParameterIssue> parameter_file_issues(const std::string& path) {
  std::vector<ParameterIssue> issues;
  for_each_section(path, issues, [](const std::string&, const YAML::Node&) {});
  return issues;
}

ParameterError::ParameterError(std::vector<ParameterIssue> issues)
    : std::runtime_error(join_issues(issues)), issues_(std::move(issues)) {}

Parameters Parameters::load(const ParameterDeclarations& declarations, const std::vector<std::string>& files,
                            const std::string& node_fqn, const std::vector<std::string>& overrides) {
  Parameters p;
  std::vector<ParameterIssue> issues;
  Context ctx{declarations, issues, p.warnings_, p.values_, p.given_};
  for (const auto& file : files) read_file(ctx, file, node_fqn);
  for (const auto& o : overrides) apply_override(ctx, o);
  fill_defaults(ctx);
  if (!issues.empty()) throw ParameterError(std::move(issues));
  return p;
}

Parameters Parameters::defaults(const ParameterDeclarations& declarations) { return load(declarations, {}, "/", {}); }

}  // namespace snake_dc::runtime
