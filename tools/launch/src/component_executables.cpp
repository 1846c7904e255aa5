#include "snake_dc/launch/component_executables.hpp"

#include <unistd.h>

#include <filesystem>

#include "snake_dc/runtime/config_files.hpp"

namespace snake_dc::launch {

std::string find_component_executable(const std::string& name) {
  namespace fs = std::filesystem;
  if (name.empty() || name.find('/') != std::string::npos) return "";
  const fs::path here = runtime::executable_dir();
  for (const fs::path& dir :
       {here, here / ".." / "sim" / "component", here / ".." / "hal" / "component",
        here / ".." / "components" / "controller", here / ".." / "components" / "foxglove_bridge"}) {
    const fs::path candidate = dir / name;
    if (fs::is_regular_file(candidate) && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
  }
  return "";
}

}  // namespace snake_dc::launch
