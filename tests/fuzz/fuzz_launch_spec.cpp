// Launch files.
#include <exception>

#include "fuzz_input_file.hpp"
#include "snake_dc/launch/launch_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = snake_dc::fuzz::input_file(data, size, "launch");
  try {
    snake_dc::launch::load_launch_spec(path);
  } catch (const std::exception&) {
  }
  return 0;
}
