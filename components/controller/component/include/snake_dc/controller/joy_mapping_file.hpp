#pragma once
/// Reading a joystick mapping file (config/teleop/joy_*.yaml):
///   joy:
///     enable_button: <index>                  (held: the sticks drive; released: the deadman)
///     linear_x:  {axis: <index>, scale: 1.0}  (each optional; absent: unused)
///     linear_y:  {axis: <index>, scale: 1.0}
///     angular_z: {axis: <index>, scale: 1.0}
/// Every problem names file, line and key.

#include <string>

#include "snake_dc/controller/gait_library_file.hpp"
#include "snake_dc/controller/teleop.hpp"

namespace snake_dc::controller {

/// Reads the mapping at `path` (a path, or one under config/). Throws GaitFileError (the config
/// error of the controller's own files) naming file, line and key.
controller::JoyMapping load_joy_mapping(const std::string& path);

}  // namespace snake_dc::controller
