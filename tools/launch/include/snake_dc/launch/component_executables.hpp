#pragma once
/// Where a launch finds the component executables: next to the running program (installed
/// bin/), or in the build tree's component folders (tools/ beside sim/, hal/, components/).

#include <string>

namespace snake_dc::launch {

/// The path of executable `name` ("snake_sim"), or "" when it is in none of those places.
std::string find_component_executable(const std::string& name);

}  // namespace snake_dc::launch
