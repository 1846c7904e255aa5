// World files: loading, then placing the obstacles they describe (what configure does next).
#include <exception>

#include "fuzz_input_file.hpp"
#include "snake_dc/sim/world_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = snake_dc::fuzz::input_file(data, size, "world");
  try {
    const auto world = snake_dc::sim::load_world_config(path);
    snake_dc::sim::place_obstacles(world);
  } catch (const std::exception&) {
  }
  return 0;
}
