#pragma once
/// Named gaits: a compound serpenoid per plane (offset, amplitude, spatial and temporal frequency,
/// phase) under a name, as CMU's snakelib keeps its gait table. The file form is
/// config/gaits/*.yaml (read by the controller component); this is the pure part.
///
/// What the paper's compliance means per gait: it shapes a plane's wave amplitude within
/// travelling half-wave windows, so it is meaningful on a plane with a travelling wave
/// (amplitude != 0 and temporal_frequency != 0): lateral undulation's lateral plane, linear
/// progression's dorsal plane, both planes of sidewinding and slithering. On rolling (a standing
/// arc rotated in place, spatial frequency ~0) the windows span the body and hold still, so
/// compliance acts as one centralised window; NC is the sensible strategy there.

#include <optional>
#include <string>
#include <vector>

#include "snake_dc/controller/controller_params.hpp"

namespace snake_dc::controller {

struct NamedGait {
  std::string name;
  std::string summary;  ///< one line: what the gait does
  GaitParams lateral;
  GaitParams dorsal;
};

/// Whether the gait bends the dorsal plane (then the controller must run with planar: false).
bool uses_dorsal_plane(const NamedGait& gait);

/// Peak joint speed of the gait's set points, |A omega| of the faster plane, rad/s.
double peak_joint_speed(const NamedGait& gait);

/// Why the controller with `params` cannot run `gait` ("" when it can): it bends the dorsal plane
/// of a planar controller, or asks the joints for more speed than transition_rate (the motors').
std::string why_not_runnable(const NamedGait& gait, const ControllerParams& params);

/// Whether `params` run exactly `gait` (its dorsal plane too, unless planar).
bool runs(const ControllerParams& params, const NamedGait& gait);

/// `params` with the gait's planes in place of theirs (the dorsal plane only when not planar).
ControllerParams with_gait(ControllerParams params, const NamedGait& gait);

class GaitLibrary {
 public:
  GaitLibrary() = default;
  explicit GaitLibrary(std::vector<NamedGait> gaits) : gaits_(std::move(gaits)) {}
  /// The gait called `name`, or nullptr.
  const NamedGait* find(const std::string& name) const;
  /// "a, b, c": every name, in file order (for messages).
  std::string names() const;
  const std::vector<NamedGait>& gaits() const { return gaits_; }

 private:
  std::vector<NamedGait> gaits_;
};

}  // namespace snake_dc::controller
