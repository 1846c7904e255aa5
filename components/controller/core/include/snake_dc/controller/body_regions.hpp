#pragma once
/// Body regions for the "region" absition frame: the body split into equal lengths from the head
/// (anterior, mid-section, posterior for three), each keeping its own absition, friction offset and
/// DS mode while the travelling windows pass through it (paper Figs. 2 and 5 name windows by region).

#include <cmath>
#include <cstddef>

#include "snake_dc/controller/friction_calibration.hpp"
#include "snake_dc/controller/types.hpp"

namespace snake_dc::controller {

/// State of one body region of one plane.
struct BodyRegion {
  /// Amplitude deviation of the region, last step, rad: the mean of A(s_i) - A0 over its joints
  /// (source "desired"), or the least-squares amplitude of the measured joint angles minus A0
  /// ("measured").
  double deviation = 0.0;
  double absition = 0.0;         ///< eq. 7 over the region, rad·s
  double friction_offset = 0.0;  ///< c subtracted in the absition, rad
  ComplianceMode mode = ComplianceMode::kNominal;
  FrictionCalibration calibration;
};

/// Region (0 = head) holding body position s in [0, 1] when the body has `count` equal regions.
/// Boundaries belong to the tail-side region; a tolerance keeps s = k/count exact in float.
inline int region_of(double s, int count) {
  const int r = static_cast<int>(std::floor(s * count + 1e-9));
  return r < 0 ? 0 : (r >= count ? count - 1 : r);
}

}  // namespace snake_dc::controller
