// Friction-offset files (what the open-ground calibration writes and a controller with
// friction_calibration: file reads at configure).
#include <exception>

#include "fuzz_input_file.hpp"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/runtime/parameters.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = snake_dc::fuzz::input_file(data, size, "friction_offsets");
  static const auto declarations = snake_dc::controller::declare_controller_parameters();
  try {
    const auto p = snake_dc::runtime::Parameters::load(declarations, {}, "/snake/controller",
                                                       {"friction_calibration:=file", "calibration_file:=" + path});
    snake_dc::controller::controller_setup_from(p);
  } catch (const std::exception&) {
  }
  return 0;
}
