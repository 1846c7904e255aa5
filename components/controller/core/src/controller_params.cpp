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

class Checker {
 public:
  explicit Checker(std::vector<ParameterError>& errors) : errors_(errors) {}

  void finite(const std::string& name, double value) {
    if (!std::isfinite(value)) fail(name, "expected a finite number, got " + format(value));
  }
  void positive(const std::string& name, double value) {
    if (!(std::isfinite(value) && value > 0.0)) fail(name, "expected a finite number > 0, got " + format(value));
  }
  void non_negative(const std::string& name, double value) {
    if (!(std::isfinite(value) && value >= 0.0)) fail(name, "expected a finite number >= 0, got " + format(value));
  }
  void fail(const std::string& name, std::string message) { errors_.push_back({name, std::move(message)}); }

 private:
  std::vector<ParameterError>& errors_;
};

void validate_plane(const ControllerParams& params, Plane plane, Checker& check) {
  const PlaneParams& p = params.plane(plane);
  const std::string prefix = std::string(to_string(plane)) + ".";
  check.finite(prefix + "amplitude", p.gait.amplitude);
  check.positive(prefix + "spatial_frequency", p.gait.spatial_frequency);
  check.finite(prefix + "temporal_frequency", p.gait.temporal_frequency);
  check.finite(prefix + "offset", p.gait.offset);
  check.finite(prefix + "phase", p.gait.phase);
  check.positive(prefix + "mass", p.mass);
  check.positive(prefix + "damping", p.damping);
  check.positive(prefix + "stiffness", p.stiffness);
  check.non_negative(prefix + "torque_deadband", p.torque_deadband);
  check.finite(prefix + "amplitude_min", p.amplitude_min);
  check.finite(prefix + "amplitude_max", p.amplitude_max);
  if (std::isfinite(p.amplitude_min) && std::isfinite(p.amplitude_max)) {
    if (!(p.amplitude_min < p.amplitude_max)) {
      check.fail(prefix + "amplitude_min", "expected amplitude_min < amplitude_max, got " + format(p.amplitude_min) +
                                               " >= " + format(p.amplitude_max));
    } else if (std::isfinite(p.gait.amplitude) &&
               (p.gait.amplitude < p.amplitude_min || p.gait.amplitude > p.amplitude_max)) {
      check.fail(prefix + "amplitude", "expected a value in [amplitude_min, amplitude_max] = [" +
                                           format(p.amplitude_min) + ", " + format(p.amplitude_max) + "], got " +
                                           format(p.gait.amplitude));
    }
  }
  check.positive(prefix + "threshold_scale", p.threshold_scale);
  check.positive(prefix + "zero_amplitude_threshold", p.zero_amplitude_threshold);
  if (p.threshold_upper && !(std::isfinite(*p.threshold_upper) && *p.threshold_upper > 0.0))
    check.fail(prefix + "threshold_upper", "expected a finite number > 0 (rad·s), got " + format(*p.threshold_upper));
  if (p.threshold_lower && !(std::isfinite(*p.threshold_lower) && *p.threshold_lower < 0.0))
    check.fail(prefix + "threshold_lower", "expected a finite number < 0 (rad·s), got " + format(*p.threshold_lower));

  // Semi-implicit Euler on M a + B v + K x is stable iff dt B/M < 2 and dt^2 K/M + 2 dt B/M < 4;
  // integration steps are capped at 2 control periods, so check there, with a factor-2 margin.
  if (p.mass > 0.0 && p.damping > 0.0 && p.stiffness > 0.0 && params.control_period > 0.0) {
    const double dt = 2.0 * params.control_period;
    const double b = dt * p.damping / p.mass;
    const double k = dt * dt * p.stiffness / p.mass;
    if (!(b < 1.0 && k + 2.0 * b < 2.0)) {
      check.fail(prefix + "mass", "admittance (mass " + format(p.mass) + ", damping " + format(p.damping) +
                                      ", stiffness " + format(p.stiffness) +
                                      ") is unstable at 2 x control_period = " + format(dt) +
                                      " s: need 2dt*B/M + dt^2*K/M < 2 and dt*B/M < 1; raise mass "
                                      "or lower damping/stiffness or control_period");
    }
  }
  if (p.gait.spatial_frequency > 0.0 && std::isfinite(p.gait.spatial_frequency) &&
      max_windows_alive(params, plane) > kMaxWindowsPerPlane) {
    check.fail(prefix + "spatial_frequency", "expected at most " + std::to_string(kMaxWindowsPerPlane) +
                                                 " windows alive, got " +
                                                 std::to_string(max_windows_alive(params, plane)) +
                                                 " for spatial_frequency " + format(p.gait.spatial_frequency));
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
  Checker check(errors);
  if (params.module_count < 2 || params.module_count > 256)
    check.fail("module_count", "expected an integer in [2, 256], got " + std::to_string(params.module_count));
  if (!(std::isfinite(params.window_slope) && params.window_slope > 0.0 && params.window_slope <= 200.0))
    check.fail("window_slope", "expected a number in (0, 200] (1/body length), got " + format(params.window_slope));
  check.non_negative("window_margin", params.window_margin);
  check.positive("control_period", params.control_period);
  check.positive("transition_rate", params.transition_rate);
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
  validate_plane(params, Plane::kLateral, check);
  if (!params.planar) validate_plane(params, Plane::kDorsal, check);
  return errors;
}

}  // namespace snake_dc::controller
