#pragma once
/// Reading YAML config files with errors that name the file, line, key and what was expected
/// ("worlds/x.yaml:7: key 'pegs.radius': expected a number in [0.001, 1], got 'big'").
/// The one reader for every config file: parameters, worlds, experiments, launch, calibration.
/// A key given twice in one map is refused with both lines (yaml-cpp keeps both silently and
/// which one a lookup returns is its own affair).

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake_dc::yaml {

/// A file that cannot be opened, is not YAML, or repeats a key. what() is "file[:line]: detail".
class YamlFileError : public std::runtime_error {
 public:
  YamlFileError(std::string file, int line, std::string detail);
  std::string file;    ///< the path as given
  int line;            ///< 1-based; 0 when the problem has no line (cannot open)
  std::string detail;  ///< the problem without the location
};

/// Parses the file at `path`; `what` names it in the error ("world file"). Throws YamlFileError.
YAML::Node load_file(const std::string& path, const std::string& what);

/// The first key given twice in one map anywhere under `node`, as an error text
/// ("duplicate key 'world.pegs.radius' (first at line 4)"); empty when there is none.
/// `line` is set to the repeat's 1-based line.
std::string find_duplicate_key(const YAML::Node& node, int& line);

/// "path:line" of a node; the path alone when the node has no position.
std::string location(const std::string& path, const YAML::Node& node);

/// Typed reads of one file's nodes; every failure throws `Error` with file:line: key.
template <class Error>
struct YamlReader {
  std::string path;

  /// Parses the file `path` (load_file); `what` names it in the error ("world file").
  static YAML::Node load(const std::string& path, const std::string& what) {
    try {
      return load_file(path, what);
    } catch (const YamlFileError& e) {
      throw Error(e.what());
    }
  }
  std::string at(const YAML::Node& n) const { return location(path, n); }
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
      fail(
          n, key,
          "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text(n) + "'");
    }
    if (v < lo || v > hi)
      fail(
          n, key,
          "expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" + text(n) + "'");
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
  /// Refuses any key of `map` not in `keys` ("unknown key 'section.k' (expected one of ...)").
  void only(const YAML::Node& map, const std::string& section, const std::set<std::string>& keys) const {
    if (!map.IsMap()) throw Error(at(map) + ": '" + section + "' must be a map");
    for (const auto& e : map) {
      const std::string k = e.first.Scalar();
      if (!keys.count(k)) {
        std::string list;
        for (const auto& x : keys) list += (list.empty() ? "" : ", ") + x;
        throw Error(at(e.first) + ": unknown key '" + (section.empty() ? k : section + "." + k) +
                    "' (expected one of " + list + ")");
      }
    }
  }
};

}  // namespace snake_dc::yaml
