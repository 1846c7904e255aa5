#pragma once
/// Where a launch finds the component executables: next to the running program, in bin/ of the
/// install or of the build tree (both hold every program: snake_dc_add_program).

#include <string>

namespace snake_dc::launch {

/// The path of executable `name` ("snake_sim"), or "" when there is none beside the running program.
std::string find_component_executable(const std::string& name);

}  // namespace snake_dc::launch
