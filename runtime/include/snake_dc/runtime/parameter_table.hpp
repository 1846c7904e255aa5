#pragma once
/// One declaration per parameter: a table binds each parameter name to a member of a component's
/// settings struct, with its description (units), range or choices and whether it changes live.
/// Declaring (and so --print-parameters and the describe service), checking values (the
/// descriptors, on load and on set_parameters), reading settings at configure and applying live
/// changes all come from the table, so a parameter is written once:
///
///   ParameterTable<HalSettings> t;
///   t.add("module_timeout", member(&HalSettings::core, &HalParams::module_timeout),
///         "no module feedback for this long is a fault, s").range(0.001, 60.0);
///
/// A field is a generic callable returning a reference to the member (so it serves const and
/// mutable settings alike): member()'s path of member pointers, or a lambda. Members may be bool, any integer (an
/// `integer` parameter), double, std::string, std::vector<double>, std::optional<double> (a double whose .nan means
/// unset) or, through add_enum(), an enum named by strings.

#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "snake_dc/runtime/parameters.hpp"

namespace snake_dc::runtime {

/// A table row's field by its members' path: member(&Settings::core, &Core::mass) picks
/// s.core.mass, of const and mutable settings alike (one row, one or two lines).
template <class... Path>
auto member(Path... path) {
  return [path...](auto& s) -> auto& { return (s.*....*path); };  // ((s.*p1).*p2)...
}

template <class Settings>
class ParameterTable {
 public:
  struct Entry {
    ParameterDescriptor descriptor;  ///< default_value is filled by declarations()
    std::function<ParameterValue(const Settings&)> get;
    std::function<void(Settings&, const ParameterValue&)> set;
  };

  /// Binds `name` to the member `field` picks; returns the descriptor for range()/one_of()/...
  template <class Field>
  ParameterDescriptor& add(const std::string& name, Field field, const std::string& description) {
    using T = std::remove_cv_t<std::remove_reference_t<decltype(field(std::declval<Settings&>()))>>;
    Entry e;
    e.descriptor.name = name;
    e.descriptor.description = description;
    e.descriptor.type = type_of<T>();
    e.get = [field](const Settings& s) { return to_value(field(s)); };
    e.set = [field](Settings& s, const ParameterValue& v) { from_value(v, field(s)); };
    return push(std::move(e));
  }

  /// Binds a string parameter to an enum member; its choices are `values` named by their
  /// to_string() (found by argument-dependent lookup, so the enum's own names are the only ones).
  template <class Field, class Enum>
  ParameterDescriptor& add_enum(const std::string& name, Field field, const std::string& description,
                                std::vector<Enum> values) {
    Entry e;
    e.descriptor.name = name;
    e.descriptor.description = description;
    e.descriptor.type = ParameterType::kString;
    for (Enum v : values) e.descriptor.choices.emplace_back(to_string(v));
    e.get = [field](const Settings& s) -> ParameterValue { return std::string(to_string(field(s))); };
    e.set = [field, values, name](Settings& s, const ParameterValue& v) {
      const auto& text = std::get<std::string>(v);
      for (Enum value : values)
        if (to_string(value) == text) {
          field(s) = value;
          return;
        }
      throw std::invalid_argument("parameter '" + name + "': '" + text + "' is not one of its choices");
    };
    return push(std::move(e));
  }

  /// The declarations, each default read from `defaults`.
  ParameterDeclarations declarations(const Settings& defaults = Settings{}) const {
    ParameterDeclarations d;
    for (const Entry& e : entries_) {
      ParameterDescriptor descriptor = e.descriptor;
      descriptor.default_value = e.get(defaults);
      d.declare(std::move(descriptor));
    }
    return d;
  }

  /// Settings from loaded (so already checked) parameters; members the table does not bind keep
  /// `base`'s values.
  Settings read(const Parameters& p, Settings base = Settings{}) const {
    for (const Entry& e : entries_) e.set(base, p.values().at(e.descriptor.name));
    return base;
  }

  /// Applies accepted live changes to `settings`. Throws std::invalid_argument for a name the
  /// table does not hold or one read only at configure (the runtime never passes those).
  void apply_live(const std::map<std::string, ParameterValue>& changes, Settings& settings) const {
    for (const auto& [name, value] : changes) {
      const Entry* e = find(name);
      if (!e || !e->descriptor.live) throw std::invalid_argument("parameter '" + name + "' does not change live");
      e->set(settings, value);
    }
  }

  const Entry* find(const std::string& name) const {
    for (const Entry& e : entries_)
      if (e.descriptor.name == name) return &e;
    return nullptr;
  }
  const std::deque<Entry>& entries() const { return entries_; }

 private:
  ParameterDescriptor& push(Entry e) {
    if (find(e.descriptor.name)) throw std::logic_error("parameter '" + e.descriptor.name + "' is in the table twice");
    entries_.push_back(std::move(e));  // a deque: earlier descriptors stay where they are
    return entries_.back().descriptor;
  }

  template <class T>
  static constexpr ParameterType type_of() {
    if constexpr (std::is_same_v<T, bool>)
      return ParameterType::kBool;
    else if constexpr (std::is_integral_v<T>)
      return ParameterType::kInteger;
    else if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::optional<double>>)
      return ParameterType::kDouble;
    else if constexpr (std::is_same_v<T, std::string>)
      return ParameterType::kString;
    else if constexpr (std::is_same_v<T, std::vector<double>>)
      return ParameterType::kDoubleArray;
    else if constexpr (std::is_same_v<T, std::vector<std::string>>)
      return ParameterType::kStringArray;
    else
      static_assert(sizeof(T) == 0, "parameter table: unsupported member type (use add_enum for enums)");
  }

  template <class T>
  static ParameterValue to_value(const T& member) {
    if constexpr (std::is_same_v<T, bool>)
      return member;
    else if constexpr (std::is_integral_v<T>)
      return static_cast<std::int64_t>(member);
    else if constexpr (std::is_same_v<T, std::optional<double>>)
      return member ? *member : NAN;
    else
      return member;
  }

  template <class T>
  static void from_value(const ParameterValue& v, T& member) {
    if constexpr (std::is_same_v<T, bool>)
      member = std::get<bool>(v);
    else if constexpr (std::is_integral_v<T>)
      member = static_cast<T>(std::get<std::int64_t>(v));
    else if constexpr (std::is_same_v<T, std::optional<double>>) {
      const double x = std::get<double>(v);
      member = std::isnan(x) ? std::nullopt : std::optional<double>(x);
    } else
      member = std::get<T>(v);
  }

  std::deque<Entry> entries_;
};

}  // namespace snake_dc::runtime
