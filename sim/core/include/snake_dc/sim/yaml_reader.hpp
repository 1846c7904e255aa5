#pragma once
/// Reading YAML config files with errors that name the file, line, key and what was expected
/// ("worlds/x.yaml:7: key 'pegs.radius': expected a number in [0.001, 1], got 'big'").
/// One reader for the world files and the experiment files; `Error` is the exception thrown.

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "snake_dc/sim/world_config.hpp"

namespace snake_dc::sim {

template <class Error>
struct YamlReader {
  std::string path;

  /// Parses the file `path`; `what` names it in the error ("world file").
  static YAML::Node load(const std::string& path, const std::string& what) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open " + what);
    try {
      return YAML::Load(in);
    } catch (const YAML::ParserException& e) {
      throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
    }
  }
  std::string at(const YAML::Node& n) const {
    return path + (n.Mark().line >= 0 ? ":" + std::to_string(n.Mark().line + 1) : "");
  }
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key, const std::string& what) const {
    throw Error(at(n) + ": key '" + key + "': " + what);
  }
  double number(const YAML::Node& n, const std::string& key, double lo, double hi) const {
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got '" + text(n) + "'");
    }
    if (!std::isfinite(v) || v < lo || v > hi)
      fail(n, key, "expected a number in [" + fmt(lo) + ", " + fmt(hi) + "], got '" + text(n) + "'");
    return v;
  }
  bool boolean(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<bool>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected true or false, got '" + text(n) + "'");
    }
  }
  std::string string(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) fail(n, key, "expected a string");
    return n.Scalar();
  }
  /// A whole number in [lo, hi].
  long long integer(const YAML::Node& n, const std::string& key, long long lo, long long hi) const {
    long long v = 0;
    try {
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      fail(n, key, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text(n) + "'");
    }
    if (v < lo || v > hi)
      fail(n, key, "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text(n) + "'");
    return v;
  }
  std::vector<std::string> strings(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence()) fail(n, key, "expected a list of strings");
    std::vector<std::string> out;
    for (const auto& e : n) out.push_back(string(e, key));
    return out;
  }
  static std::string text(const YAML::Node& n) { return n.IsScalar() ? n.Scalar() : "a non-scalar"; }
  static std::string fmt(double v) {
    std::string s = std::to_string(v);
    while (s.size() > 1 && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
    return s;
  }
  void only(const YAML::Node& map, const std::string& section, const std::set<std::string>& keys) const {
    if (!map.IsMap()) throw Error(at(map) + ": '" + section + "' must be a map");
    for (const auto& e : map) {
      const std::string k = e.first.Scalar();
      if (!keys.count(k)) {
        std::string list;
        for (const auto& x : keys) list += (list.empty() ? "" : ", ") + x;
        throw Error(at(e.first) + ": unknown key '" + section + "." + k + "' (expected one of " + list + ")");
      }
    }
  }
  /// Reads a world Region (x_min, x_max, y_min, y_max).
  void region(const YAML::Node& n, const std::string& key, Region& r) const {
    only(n, key, {"x_min", "x_max", "y_min", "y_max"});
    if (n["x_min"]) r.x_min = number(n["x_min"], key + ".x_min", -1e3, 1e3);
    if (n["x_max"]) r.x_max = number(n["x_max"], key + ".x_max", -1e3, 1e3);
    if (n["y_min"]) r.y_min = number(n["y_min"], key + ".y_min", -1e3, 1e3);
    if (n["y_max"]) r.y_max = number(n["y_max"], key + ".y_max", -1e3, 1e3);
    if (!(r.x_min < r.x_max && r.y_min < r.y_max))
      throw Error(at(n) + ": key '" + key + "': expected x_min < x_max and y_min < y_max");
  }
};

}  // namespace snake_dc::sim
