#pragma once
/// Parameters of the directional-compliance controller, in SI units, with the paper's defaults.

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "snake_dc/controller/types.hpp"

namespace snake_dc::controller {

/// Serpenoid wave of one plane: theta(s, t) = offset + A(s, t) sin(eta s - omega t + phase).
struct GaitParams {
  double amplitude = M_PI / 5.0;          ///< A0, nominal amplitude of every new window, rad
  double spatial_frequency = 2.0 * M_PI;  ///< eta, rad per body length (> 0)
  double temporal_frequency = 1.5;        ///< omega, rad/s (sign sets the travel direction)
  double offset = 0.0;                    ///< kappa, rad
  double phase = 0.0;                     ///< phi, rad
};

/// The same wave: every field equal.
inline bool operator==(const GaitParams& a, const GaitParams& b) {
  return a.amplitude == b.amplitude && a.spatial_frequency == b.spatial_frequency &&
         a.temporal_frequency == b.temporal_frequency && a.offset == b.offset && a.phase == b.phase;
}
inline bool operator!=(const GaitParams& a, const GaitParams& b) { return !(a == b); }

/// Shape-based compliance and directional-compliance settings of one plane.
struct PlaneParams {
  GaitParams gait;
  double mass = 0.5;             ///< M of the amplitude admittance, N·m·s²/rad (> 0)
  double damping = 3.0;          ///< B, N·m·s/rad (> 0)
  double stiffness = 5.0;        ///< K, N·m/rad (> 0)
  double torque_deadband = 0.0;  ///< |tau_ext| below this is ignored (soft deadband), N·m (>= 0)
  double amplitude_min = -1.5;   ///< lower clamp of a window's amplitude, rad
  double amplitude_max = 1.5;    ///< upper clamp of a window's amplitude, rad
  /// Thresholds are +-threshold_scale * |A0| (paper: 2), rad·s.
  double threshold_scale = 2.0;
  /// Threshold magnitude used instead when |A0| is (near) zero, rad·s (> 0).
  double zero_amplitude_threshold = 0.5;
  /// Explicit thresholds, rad·s; when set they replace the derived ones (lower < 0 < upper).
  std::optional<double> threshold_upper;
  std::optional<double> threshold_lower;
};

/// Everything the controller needs; validate() before constructing a controller.
struct ControllerParams {
  int module_count = 16;                      ///< N >= 2, numbered from the head
  bool planar = true;                         ///< true: only the lateral plane moves, dorsal set points are 0
  Plane head_module_plane = Plane::kLateral;  ///< plane of module 0; planes then alternate
  Strategy strategy = Strategy::kDynamicalSystem;
  double window_slope = 30.0;  ///< m, sigmoid slope of the activation windows, 1/body length (> 0)
  /// How far beyond the head and tail a window lives (so births and deaths are smooth), body lengths.
  double window_margin = 0.2;
  /// One window spanning the whole body for the whole run (the paper's Fig. 3: "control of the
  /// robot is fully centralized") instead of the travelling half-wave windows.
  bool centralised = false;
  double control_period = 0.005;  ///< nominal step, s (> 0); integration steps are capped at 2x this
  /// Where absition, friction offset and DS mode are kept: per travelling window or per body region.
  AbsitionFrame absition_frame = AbsitionFrame::kWindow;
  /// Body regions of equal length from the head for the "region" frame (paper: anterior,
  /// mid-section, posterior), 1..kMaxBodyRegions, each holding a joint of every moving plane.
  int region_count = 3;
  /// What the region absition integrates: A_d (the paper) or the shape the joints reached
  /// ("measured": needs the region frame; on series-elastic joints the body can be forced much
  /// further from its shape than A_d shows).
  AbsitionSource absition_source = AbsitionSource::kDesired;
  /// When a window in PDC/NDC returns to NC (Sec. III-C).
  ExitRule exit_rule = ExitRule::kZero;
  /// Largest set-point speed while a gait change is blended in (set_gait), rad/s (> 0): the SEA
  /// Snake's motor speed limit (params/sim_sea_snake_actuator.yaml), so no transition asks for a
  /// step the joints cannot make. Outside transitions the set points pass unchanged.
  double transition_rate = 2.2089;
  PlaneParams lateral;
  PlaneParams dorsal;

  /// The plane's parameters.
  const PlaneParams& plane(Plane p) const { return p == Plane::kLateral ? lateral : dorsal; }
  PlaneParams& plane(Plane p) { return p == Plane::kLateral ? lateral : dorsal; }
};

/// One violated bound: `parameter` is the dotted parameter name used in the ROS 2 parameter file.
struct ParameterError {
  std::string parameter;
  std::string message;  ///< what was expected and what was given
};

/// All violations (empty when valid). Checks ranges, finiteness, threshold order and the
/// stability of the semi-implicit integration at 2x control_period.
std::vector<ParameterError> validate(const ControllerParams& params);

/// Upper (positive) DS threshold of a plane, rad·s.
double threshold_upper(const PlaneParams& plane);
/// Lower (negative) DS threshold of a plane, rad·s.
double threshold_lower(const PlaneParams& plane);

/// Largest number of windows that can be alive in a plane with these parameters.
int max_windows_alive(const ControllerParams& params, Plane plane);

/// Capacity of the fixed window storage of one plane (no allocation in step()).
inline constexpr int kMaxWindowsPerPlane = 32;
/// Capacity of the fixed region storage of one plane.
inline constexpr int kMaxBodyRegions = 8;
/// Bounds validate() holds module_count and transition_rate (rad/s) to; the parameter table's
/// ranges are these (said once). 1e6 rad/s: no limit in effect (a gait change taken at once).
inline constexpr int kMinModules = 2, kMaxModules = 256;
inline constexpr double kMinTransitionRate = 0.01, kMaxTransitionRate = 1e6;

}  // namespace snake_dc::controller
