#include "snake_dc/launch/component_executables.hpp"

#include <unistd.h>

#include <filesystem>

#include "snake_dc/runtime/config_files.hpp"

namespace snake_dc::launch {

std::string find_component_executable(const std::string& name) {
  namespace fs = std::filesystem;
  if (name.empty() || name.find('/') != std::string::npos) return "";
  // Every program is built into bin/ as it is installed (snake_dc_add_program): a sibling.
  const fs::path candidate = fs::path(runtime::executable_dir()) / name;
  return fs::is_regular_file(candidate) && ::access(candidate.c_str(), X_OK) == 0 ? candidate.string() : "";
}

}  // namespace snake_dc::launch
