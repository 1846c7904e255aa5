// Parameter files (ROS 2 YAML): the issue check and the controller's full load with validation.
#include <exception>

#include "fuzz_input_file.hpp"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/runtime/parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = snake_dc::fuzz::input_file(data, size, "parameters");
  static const auto declarations = snake_dc::controller::declare_controller_parameters();
  try {
    snake_dc::runtime::parameter_file_issues(path);
  } catch (const std::exception&) {
  }
  try {
    snake_dc::runtime::Parameters::load(declarations, {path}, "/snake/controller", {});
  } catch (const std::exception&) {  // a refused file: what we want; a crash is what we look for
  }
  return 0;
}
