// Module calibration files.
#include <exception>

#include "fuzz_input_file.hpp"
#include "snake_dc/hal/module_calibration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = snake_dc::fuzz::input_file(data, size, "calibration");
  try {
    snake_dc::hal::load_calibration(path);
  } catch (const std::exception&) {
  }
  return 0;
}
