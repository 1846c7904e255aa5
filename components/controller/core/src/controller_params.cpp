#include "snake_dc/controller/controller_params.hpp"

#include <cmath>
#include <sstream>

namespace snake_dc::controller {
namespace {

constexpr double kZeroAmplitude = 1e-9;  // |A0| below this uses zero_amplitude_threshold

std::string format(double value) {
  std::ostringstream out;
  out.precision(6);
  out << value;
  return out.str();
}

/// Checks of one scope (a plane's "lateral." or none): the names are built only for a failure,
/// so a gait change that passes (every teleop step) allocates nothing.
class Checker {
 public:
  Checker(std::vector<ParameterError>& errors, const char* prefix) : errors_(errors), prefix_(prefix) {}

  void finite(const char* name, double value) {
    if (!std::isfinite(value)) fail(name, "expected a finite number, got " + format(value));
  }
  void positive(const char* name, double value) {
    if (!(std::isfinite(value) && value > 0.0)) fail(name, "expected a finite number > 0, got " + format(value));
  }
  void non_negative(const char* name, double value) {
    if (!(std::isfinite(value) && value >= 0.0)) fail(name, "expected a finite number >= 0, got " + format(value));
  }
  void fail(const char* name, std::string message) {
    errors_.push_back({std::string(prefix_) + name, std::move(message)});
  }

 private:
  std::vector<ParameterError>& errors_;
  const char* prefix_;
};

void validate_plane(const ControllerParams& params, Plane plane, std::vector<ParameterError>& errors) {
  const PlaneParams& p = params.plane(plane);
  Checker check(errors, plane == Plane::kLateral ? "lateral." : "dorsal.");
  check.finite("amplitude", p.gait.amplitude);
  check.positive("spatial_frequency", p.gait.spatial_frequency);
  check.finite("temporal_frequency", p.gait.temporal_frequency);
  check.finite("offset", p.gait.offset);
  check.finite("phase", p.gait.phase);
  check.positive("mass", p.mass);
  check.positive("damping", p.damping);
  check.positive("stiffness", p.stiffness);
  check.non_negative("torque_deadband", p.torque_deadband);
  check.finite("amplitude_min", p.amplitude_min);
  check.finite("amplitude_max", p.amplitude_max);
  if (std::isfinite(p.amplitude_min) && std::isfinite(p.amplitude_max)) {
    if (!(p.amplitude_min < p.amplitude_max)) {
      check.fail("amplitude_min", "expected amplitude_min < amplitude_max, got " + format(p.amplitude_min) +
                                      " >= " + format(p.amplitude_max));
    } else if (std::isfinite(p.gait.amplitude) &&
               (p.gait.amplitude < p.amplitude_min || p.gait.amplitude > p.amplitude_max)) {
      check.fail("amplitude", "expected a value in [amplitude_min, amplitude_max] = [" + format(p.amplitude_min) +
                                  ", " + format(p.amplitude_max) + "], got " + format(p.gait.amplitude));
    }
  }
  check.positive("threshold_scale", p.threshold_scale);
  check.positive("zero_amplitude_threshold", p.zero_amplitude_threshold);
  if (p.threshold_upper && !(std::isfinite(*p.threshold_upper) && *p.threshold_upper > 0.0))
    check.fail("threshold_upper", "expected a finite number > 0 (rad·s), got " + format(*p.threshold_upper));
  if (p.threshold_lower && !(std::isfinite(*p.threshold_lower) && *p.threshold_lower < 0.0))
    check.fail("threshold_lower", "expected a finite number < 0 (rad·s), got " + format(*p.threshold_lower));

  // Semi-implicit Euler on M a + B v + K x is stable iff dt B/M < 2 and dt^2 K/M + 2 dt B/M < 4;
  // integration steps are capped at 2 control periods, so check there, with a factor-2 margin.
  if (p.mass > 0.0 && p.damping > 0.0 && p.stiffness > 0.0 && params.control_period > 0.0) {
    const double dt = 2.0 * params.control_period;
    const double b = dt * p.damping / p.mass;
    const double k = dt * dt * p.stiffness / p.mass;
    if (!(b < 1.0 && k + 2.0 * b < 2.0)) {
      check.fail("mass", "admittance (mass " + format(p.mass) + ", damping " + format(p.damping) + ", stiffness " +
                             format(p.stiffness) + ") is unstable at 2 x control_period = " + format(dt) +
                             " s: need 2dt*B/M + dt^2*K/M < 2 and dt*B/M < 1; raise mass "
                             "or lower damping/stiffness or control_period");
    }
  }
  if (p.gait.spatial_frequency > 0.0 && std::isfinite(p.gait.spatial_frequency) &&
      max_windows_alive(params, plane) > kMaxWindowsPerPlane) {
    check.fail("spatial_frequency", "expected at most " + std::to_string(kMaxWindowsPerPlane) + " windows alive, got " +
                                        std::to_string(max_windows_alive(params, plane)) + " for spatial_frequency " +
                                        format(p.gait.spatial_frequency));
  }
}

}  // namespace

double threshold_upper(const PlaneParams& plane) {
  if (plane.threshold_upper) return *plane.threshold_upper;
  const double a0 = std::abs(plane.gait.amplitude);
  return a0 > kZeroAmplitude ? plane.threshold_scale * a0 : plane.zero_amplitude_threshold;
}

double threshold_lower(const PlaneParams& plane) {
  if (plane.threshold_lower) return *plane.threshold_lower;
  const double a0 = std::abs(plane.gait.amplitude);
  return a0 > kZeroAmplitude ? -plane.threshold_scale * a0 : -plane.zero_amplitude_threshold;
}

int max_windows_alive(const ControllerParams& params, Plane plane) {
  // A window is alive while it overlaps a span of 1 + 2 margin body lengths; windows are pi/eta long.
  const double span = 1.0 + 2.0 * std::max(0.0, params.window_margin);
  const double half_waves = span * params.plane(plane).gait.spatial_frequency / M_PI;
  if (!std::isfinite(half_waves)) return kMaxWindowsPerPlane + 1;
  return static_cast<int>(std::ceil(half_waves)) + 1;
}

std::vector<ParameterError> validate(const ControllerParams& params) {
  std::vector<ParameterError> errors;
  Checker check(errors, "");
  if (params.module_count < kMinModules || params.module_count > kMaxModules)
    check.fail("module_count", "expected an integer in [" + std::to_string(kMinModules) + ", " +
                                   std::to_string(kMaxModules) + "], got " + std::to_string(params.module_count));
  if (!(std::isfinite(params.window_slope) && params.window_slope > 0.0 && params.window_slope <= 200.0))
    check.fail("window_slope", "expected a number in (0, 200] (1/body length), got " + format(params.window_slope));
  check.non_negative("window_margin", params.window_margin);
  check.positive("control_period", params.control_period);
  if (!(params.transition_rate >= kMinTransitionRate && params.transition_rate <= kMaxTransitionRate))
    check.fail("transition_rate", "expected a number in [" + format(kMinTransitionRate) + ", " +
                                      format(kMaxTransitionRate) + "] (rad/s), got " + format(params.transition_rate));
  if (params.region_count < 1 || params.region_count > kMaxBodyRegions)
    check.fail("region_count", "expected an integer in [1, " + std::to_string(kMaxBodyRegions) + "], got " +
                                   std::to_string(params.region_count));
  else if (params.module_count >= 2 && 2 * params.region_count > params.module_count)
    check.fail("region_count", "expected at most module_count / 2 = " + std::to_string(params.module_count / 2) +
                                   " (a joint of each plane in every region), got " +
                                   std::to_string(params.region_count));
  if (params.absition_source == AbsitionSource::kMeasured && params.absition_frame != AbsitionFrame::kRegion)
    check.fail("absition_source",
               "expected 'desired' with absition_frame 'window' ('measured' is kept per body region), got 'measured'");
  validate_plane(params, Plane::kLateral, errors);
  if (!params.planar) validate_plane(params, Plane::kDorsal, errors);
  return errors;
}

}  // namespace snake_dc::controller
