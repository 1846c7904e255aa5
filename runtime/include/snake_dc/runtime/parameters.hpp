#pragma once
/// ROS 2 parameters: declarations with type, default, range and description; ROS 2 parameter
/// files (`<node>: ros__parameters: ...`, `/**` wildcard, nested maps as dotted names) read with
/// yaml-cpp; command-line overrides `key:=value`. Every problem names file, line, key and the
/// expectation, and nothing is applied unless everything is valid.

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace snake_dc::runtime {

enum class ParameterType { kBool, kInteger, kDouble, kString, kDoubleArray, kStringArray };
/// "bool", "integer", "double", "string", "double array", "string array".
std::string to_string(ParameterType type);

using ParameterValue =
    std::variant<bool, std::int64_t, double, std::string, std::vector<double>, std::vector<std::string>>;
/// YAML-like text of a value ("0.5", "[1, 2]", "ds").
std::string to_string(const ParameterValue& value);

/// What a component accepts for one parameter.
struct ParameterDescriptor {
  std::string name;  ///< dotted: "lateral.stiffness"
  ParameterType type = ParameterType::kDouble;
  std::optional<ParameterValue> default_value;  ///< nullopt: required
  std::string description;                      ///< with units
  std::optional<double> min;                    ///< inclusive, numbers (and array elements)
  std::optional<double> max;
  std::vector<std::string> choices;  ///< allowed strings, when not empty
  bool live = false;                 ///< may change while configured (set_parameters); otherwise read at configure

  /// Bounds: [lo, hi], >= lo, <= hi (numbers, and every element of a double array).
  ParameterDescriptor& range(double lo, double hi) {
    min = lo;
    max = hi;
    return *this;
  }
  ParameterDescriptor& at_least(double lo) {
    min = lo;
    return *this;
  }
  ParameterDescriptor& at_most(double hi) {
    max = hi;
    return *this;
  }
  /// The allowed values of a string.
  ParameterDescriptor& one_of(std::vector<std::string> allowed) {
    choices = std::move(allowed);
    return *this;
  }
  /// May change while the node is inactive or active (the component applies it at once).
  ParameterDescriptor& changes_live() {
    live = true;
    return *this;
  }
  /// No default: the parameter must be given.
  ParameterDescriptor& required() {
    default_value.reset();
    return *this;
  }
};

/// A component's declared parameters.
class ParameterDeclarations {
 public:
  /// Declares one parameter (names are unique; a second declaration replaces the first).
  ParameterDeclarations& declare(ParameterDescriptor descriptor);
  /// Declares a parameter of each type with its default and description (with units); the
  /// result takes range()/at_least()/one_of()/required():
  ///   d.add_double("lateral.stiffness", 5.0, "K, N·m/rad").at_least(0.0);
  ParameterDescriptor& add_bool(const std::string& name, bool value, const std::string& description);
  ParameterDescriptor& add_int(const std::string& name, std::int64_t value, const std::string& description);
  ParameterDescriptor& add_double(const std::string& name, double value, const std::string& description);
  ParameterDescriptor& add_string(const std::string& name, const std::string& value, const std::string& description);
  ParameterDescriptor& add_double_array(const std::string& name, std::vector<double> value,
                                        const std::string& description);
  ParameterDescriptor& add_string_array(const std::string& name, std::vector<std::string> value,
                                        const std::string& description);
  const ParameterDescriptor* find(const std::string& name) const;
  const std::map<std::string, ParameterDescriptor>& all() const { return declared_; }

 private:
  std::map<std::string, ParameterDescriptor> declared_;
};

/// Why `value` does not fit declaration `d` ("expected a double in [0, 1], got 3"); empty when it
/// does. An integer fits a double declaration (as in the files); other types must match.
std::string value_error(const ParameterDescriptor& d, const ParameterValue& value);

/// One problem in the parameters: where, which key, what was expected.
struct ParameterIssue {
  std::string source;  ///< file path, or "<command line>"
  int line = 0;        ///< 1-based; 0 when unknown
  std::string key;     ///< dotted parameter name; empty for file-level problems
  std::string message;
  /// "config/x.yaml:12: parameter 'lateral.mass': expected a double >= 0, got 'abc'".
  std::string to_string() const;
};

/// Thrown by Parameters::load; what() lists every issue, one per line.
class ParameterError : public std::runtime_error {
 public:
  explicit ParameterError(std::vector<ParameterIssue> issues);
  const std::vector<ParameterIssue>& issues() const { return issues_; }

 private:
  std::vector<ParameterIssue> issues_;
};

/// A validated, complete set of values for one node.
/// The problems of a parameter file that need no declarations to see: cannot open, YAML syntax,
/// a key given twice, a section without 'ros__parameters' (what launch checks before starting).
std::vector<ParameterIssue> parameter_file_issues(const std::string& path);

class Parameters {
 public:
  /// Reads `files` in order (later files and then overrides win) for node `node_fqn`
  /// ("/snake/controller"; entries "/**", "controller" and "/snake/controller" apply), checks them
  /// against the declarations and fills in defaults. Throws ParameterError with every issue.
  static Parameters load(const ParameterDeclarations& declarations, const std::vector<std::string>& files,
                         const std::string& node_fqn, const std::vector<std::string>& overrides = {});
  /// Only the defaults (throws ParameterError when a required parameter has none).
  static Parameters defaults(const ParameterDeclarations& declarations);

  bool get_bool(const std::string& name) const { return get<bool>(name); }
  std::int64_t get_int(const std::string& name) const { return get<std::int64_t>(name); }
  double get_double(const std::string& name) const { return get<double>(name); }
  const std::string& get_string(const std::string& name) const { return get<std::string>(name); }
  const std::vector<double>& get_double_array(const std::string& name) const { return get<std::vector<double>>(name); }
  const std::vector<std::string>& get_string_array(const std::string& name) const {
    return get<std::vector<std::string>>(name);
  }
  /// Replaces a value (already checked with value_error) and marks it given.
  void set(const std::string& name, ParameterValue value) {
    values_[name] = std::move(value);
    given_[name] = true;
  }
  /// Whether a value was given (file or override) rather than defaulted.
  bool is_set(const std::string& name) const { return given_.count(name) > 0; }
  const std::map<std::string, ParameterValue>& values() const { return values_; }
  /// What was read but not refused: a parameter file with no section for the node.
  const std::vector<ParameterIssue>& warnings() const { return warnings_; }
  /// The values as a ROS 2 parameter file for `node_name` (nested maps), for run records.
  std::string to_yaml(const std::string& node_name) const;

 private:
  template <class T>
  const T& get(const std::string& name) const {
    auto it = values_.find(name);
    if (it == values_.end()) throw std::out_of_range("parameter '" + name + "' is not declared");
    return std::get<T>(it->second);  // type fixed by the declaration
  }
  std::map<std::string, ParameterValue> values_;
  std::map<std::string, bool> given_;
  std::vector<ParameterIssue> warnings_;
};

}  // namespace snake_dc::runtime
