#include "snake_dc/controller/gait_library.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace snake_dc::controller {

bool uses_dorsal_plane(const NamedGait& gait) { return gait.dorsal.amplitude != 0.0 || gait.dorsal.offset != 0.0; }

double peak_joint_speed(const NamedGait& gait) {
  return std::max(std::abs(gait.lateral.amplitude * gait.lateral.temporal_frequency),
                  std::abs(gait.dorsal.amplitude * gait.dorsal.temporal_frequency));
}

std::string why_not_runnable(const NamedGait& gait, const ControllerParams& params) {
  if (params.planar && uses_dorsal_plane(gait))
    return "gait '" + gait.name + "' bends the dorsal plane: it needs planar: false";
  const double speed = peak_joint_speed(gait);
  if (speed > params.transition_rate) {
    char text[160];
    std::snprintf(text, sizeof text, "gait '%s' asks %.4g rad/s of the joints, beyond transition_rate = %.4g rad/s",
                  gait.name.c_str(), speed, params.transition_rate);
    return text;
  }
  return {};
}

bool runs(const ControllerParams& params, const NamedGait& gait) {
  return params.lateral.gait == gait.lateral && (params.planar || params.dorsal.gait == gait.dorsal);
}

ControllerParams with_gait(ControllerParams params, const NamedGait& gait) {
  params.lateral.gait = gait.lateral;
  if (!params.planar) params.dorsal.gait = gait.dorsal;
  return params;
}

const NamedGait* GaitLibrary::find(const std::string& name) const {
  for (const NamedGait& g : gaits_)
    if (g.name == name) return &g;
  return nullptr;
}

std::string GaitLibrary::names() const {
  std::string out;
  for (const NamedGait& g : gaits_) out += (out.empty() ? "" : ", ") + g.name;
  return out;
}

}  // namespace snake_dc::controller
