// Experiment files.
#include <exception>

#include "fuzz_input_file.hpp"
#include "snake_dc/experiment/experiment_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = snake_dc::fuzz::input_file(data, size, "experiment");
  try {
    snake_dc::experiment::load_experiment_config(path);
  } catch (const std::exception&) {
  }
  return 0;
}
