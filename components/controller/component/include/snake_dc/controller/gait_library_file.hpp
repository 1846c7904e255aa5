#pragma once
/// Reading a gait library file (config/gaits/*.yaml):
///   gaits:
///     <name>:
///       summary: "one line"
///       lateral: {amplitude: rad, spatial_frequency: rad/body length (> 0),
///                 temporal_frequency: rad/s, offset: rad (0), phase: rad (0)}
///       dorsal:  {...}   (absent: still, with the lateral plane's frequencies)
/// Every problem names file, line and key; nothing is returned unless the whole file is valid.

#include <stdexcept>
#include <string>

#include "snake_dc/controller/gait_library.hpp"

namespace snake_dc::controller {

class GaitFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the library at `path` (a path, or one under config/: "gaits/sea_snake.yaml").
/// Throws GaitFileError ("config/gaits/x.yaml:7: key 'gaits.roll.lateral.amplitude': expected ...").
controller::GaitLibrary load_gait_library(const std::string& path);

}  // namespace snake_dc::controller
