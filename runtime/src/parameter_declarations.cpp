#include "snake_dc/runtime/parameters.hpp"

// What a component declares: the parameters, their types, defaults, ranges and choices.
namespace snake_dc::runtime {

ParameterDeclarations& ParameterDeclarations::declare(ParameterDescriptor descriptor) {
  const std::string name = descriptor.name;
  declared_[name] = std::move(descriptor);
  return *this;
}

namespace {
ParameterDescriptor& put(std::map<std::string, ParameterDescriptor>& declared, const std::string& name,
                         ParameterType type, ParameterValue value, const std::string& description) {
  ParameterDescriptor& d = declared[name] = ParameterDescriptor{};
  d.name = name;
  d.type = type;
  d.default_value = std::move(value);
  d.description = description;
  return d;
}
}  // namespace

ParameterDescriptor& ParameterDeclarations::add_bool(const std::string& name, bool value,
                                                     const std::string& description) {
  return put(declared_, name, ParameterType::kBool, value, description);
}
ParameterDescriptor& ParameterDeclarations::add_int(const std::string& name, std::int64_t value,
                                                    const std::string& description) {
  return put(declared_, name, ParameterType::kInteger, value, description);
}
ParameterDescriptor& ParameterDeclarations::add_double(const std::string& name, double value,
                                                       const std::string& description) {
  return put(declared_, name, ParameterType::kDouble, value, description);
}
ParameterDescriptor& ParameterDeclarations::add_string(const std::string& name, const std::string& value,
                                                       const std::string& description) {
  return put(declared_, name, ParameterType::kString, value, description);
}
ParameterDescriptor& ParameterDeclarations::add_double_array(const std::string& name, std::vector<double> value,
                                                             const std::string& description) {
  return put(declared_, name, ParameterType::kDoubleArray, std::move(value), description);
}
ParameterDescriptor& ParameterDeclarations::add_string_array(const std::string& name, std::vector<std::string> value,
                                                             const std::string& description) {
  return put(declared_, name, ParameterType::kStringArray, std::move(value), description);
}

const ParameterDescriptor* ParameterDeclarations::find(const std::string& name) const {
  auto it = declared_.find(name);
  return it == declared_.end() ? nullptr : &it->second;
}

}  // namespace snake_dc::runtime
