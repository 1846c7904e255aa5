#include "snake_dc/controller/directional_compliance_controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "snake_dc/controller/directional_compliance.hpp"
#include "snake_dc/controller/shape_admittance.hpp"

namespace snake_dc::controller {
namespace {

std::string describe(const std::vector<ParameterError>& errors) {
  std::string text = "invalid controller parameters:";
  for (const auto& e : errors) text += "\n  " + e.parameter + ": " + e.message;
  return text;
}

double soft_deadband(double value, double band) {
  if (value > band) return value - band;
  if (value < -band) return value + band;
  return 0.0;
}

}  // namespace

DirectionalComplianceController::DirectionalComplianceController(const ControllerParams& params) : params_(params) {
  if (auto errors = validate(params_); !errors.empty()) throw std::invalid_argument(describe(errors));
  const auto n = static_cast<Eigen::Index>(params_.module_count);
  setpoints_ = Eigen::VectorXd::Zero(n);
  previous_setpoints_ = Eigen::VectorXd::Zero(n);
  used_torque_ = Eigen::VectorXd::Zero(n);
  configure_plane(Plane::kLateral);
  configure_plane(Plane::kDorsal);
  reset();
}

void DirectionalComplianceController::configure_plane(Plane plane) {
  PlaneData& data = planes_[index(plane)];
  data.enabled = plane == Plane::kLateral || !params_.planar;
  data.joints.clear();
  data.s.clear();
  const int n = params_.module_count;
  const int first = params_.head_module_plane == plane ? 0 : 1;
  for (int i = first; i < n; i += 2) {
    data.joints.push_back(i);
    data.s.push_back(static_cast<double>(i) / static_cast<double>(n - 1));
  }
  data.sin_psi.assign(data.joints.size(), 0.0);
  data.joint_region.clear();
  data.region_joints.fill(0);
  for (double s : data.s) {
    data.joint_region.push_back(region_of(s, params_.region_count));
    ++data.region_joints[static_cast<std::size_t>(data.joint_region.back())];
  }
  data.weights.assign(data.joints.size() * kMaxWindowsPerPlane, 0.0);
  const GaitParams& gait = params_.plane(plane).gait;
  data.windows.configure(gait.spatial_frequency, gait.phase, params_.window_slope, params_.window_margin,
                         params_.centralised);
  update_spatial_terms(plane);
}

void DirectionalComplianceController::update_spatial_terms(Plane plane) {
  PlaneData& data = planes_[index(plane)];
  const GaitParams& gait = params_.plane(plane).gait;
  data.sin_spatial.resize(data.s.size());
  data.cos_spatial.resize(data.s.size());
  data.sigmoid_factor.resize(data.s.size());
  for (std::size_t i = 0; i < data.s.size(); ++i) {
    const double spatial = gait.spatial_frequency * data.s[i] + gait.phase;
    data.sin_spatial[i] = std::sin(spatial);
    data.cos_spatial[i] = std::cos(spatial);
    data.sigmoid_factor[i] = data.windows.sigmoid_factor(data.s[i]);
  }
}

void DirectionalComplianceController::reset() {
  for (Plane plane : {Plane::kLateral, Plane::kDorsal}) {
    PlaneData& data = planes_[index(plane)];
    const GaitParams& gait = params_.plane(plane).gait;
    data.temporal_phase = 0.0;
    data.windows.configure(gait.spatial_frequency, gait.phase, params_.window_slope, params_.window_margin,
                           params_.centralised);
    data.calibration.reset();
    for (BodyRegion& r : data.regions) {
      const double offset = r.friction_offset;
      r = BodyRegion{};
      r.friction_offset = offset;
      r.mode = initial_mode(params_.strategy);
    }
  }
  started_ = false;
  calibrating_ = false;
  transitioning_ = false;
  last_time_ = 0.0;
  max_tracking_error_ = 0.0;
  used_torque_.setZero();
  // Set points of the nominal shape at t = 0, so a caller can command before the first step.
  for (Plane plane : {Plane::kLateral, Plane::kDorsal}) step_plane(plane, 0.0, 0.0, nullptr);
}

StepStatus DirectionalComplianceController::step(double time, const Eigen::Ref<const Eigen::VectorXd>& joint_angles,
                                                 const Eigen::Ref<const Eigen::VectorXd>& external_torque) {
  const auto n = static_cast<Eigen::Index>(params_.module_count);
  if (joint_angles.size() != n || external_torque.size() != n) return StepStatus::kRejectedSize;
  if (!joint_angles.allFinite() || !external_torque.allFinite()) return StepStatus::kRejectedNonFinite;
  if (!std::isfinite(time) || (started_ && time < last_time_)) return StepStatus::kRejectedTime;

  const double dt = started_ ? time - last_time_ : 0.0;
  const double dt_integrate = std::min(dt, 2.0 * params_.control_period);
  max_tracking_error_ = (setpoints_ - joint_angles).cwiseAbs().maxCoeff();
  for (Plane plane : {Plane::kLateral, Plane::kDorsal}) {
    const double band = params_.plane(plane).torque_deadband;
    for (Eigen::Index joint : planes_[index(plane)].joints)
      used_torque_[joint] = soft_deadband(external_torque[joint], band);
  }
  if (transitioning_) previous_setpoints_ = setpoints_;  // same size: no allocation
  for (Plane plane : {Plane::kLateral, Plane::kDorsal}) step_plane(plane, dt, dt_integrate, &joint_angles);
  if (transitioning_) {
    const double limit = params_.transition_rate * dt;
    double behind = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      const double wanted = setpoints_[i] - previous_setpoints_[i];
      const double taken = std::clamp(wanted, -limit, limit);
      behind = std::max(behind, std::abs(wanted - taken));
      setpoints_[i] = previous_setpoints_[i] + taken;
    }
    transitioning_ = behind > 0.0;
  }
  started_ = true;
  last_time_ = time;
  return StepStatus::kOk;
}

void DirectionalComplianceController::step_plane(Plane plane, double dt, double dt_integrate,
                                                 const Eigen::Ref<const Eigen::VectorXd>* angles) {
  PlaneData& data = planes_[index(plane)];
  const PlaneParams& p = params_.plane(plane);
  if (!data.enabled) {
    for (Eigen::Index joint : data.joints) setpoints_[joint] = 0.0;
    return;
  }
  const GaitParams& gait = p.gait;
  data.temporal_phase += gait.temporal_frequency * dt;
  data.windows.update(data.temporal_phase, gait.amplitude, initial_mode(params_.strategy));

  const std::size_t joint_count = data.joints.size();
  const std::size_t window_count = data.windows.size();
  // sin(eta s - tau + phi) = sin(eta s + phi) cos(tau) - cos(eta s + phi) sin(tau): two trig
  // calls per plane instead of one per joint.
  const double sin_tau = std::sin(data.temporal_phase), cos_tau = std::cos(data.temporal_phase);
  for (std::size_t i = 0; i < joint_count; ++i) {
    data.sin_psi[i] = data.sin_spatial[i] * cos_tau - data.cos_spatial[i] * sin_tau;
  }
  data.windows.weights_batch(data.sigmoid_factor.data(), joint_count, data.weights.data(), kMaxWindowsPerPlane);

  const AdmittanceGains gains{p.mass, p.damping, p.stiffness};
  const double lower = threshold_lower(p);
  const double upper = threshold_upper(p);
  const double joints_inv = 1.0 / static_cast<double>(joint_count);
  const double window_length = M_PI / gait.spatial_frequency;  // body lengths
  const bool by_region = params_.absition_frame == AbsitionFrame::kRegion;
  const int region_count = params_.region_count;
  const ExitRule rule = params_.exit_rule;
  std::array<int, kMaxWindowsPerPlane> home_region{};
  for (std::size_t j = 0; j < window_count; ++j) {
    Window& w = data.windows[j];
    double force = 0.0;
    double coverage = 0.0;
    for (std::size_t i = 0; i < joint_count; ++i) {
      const double weight = data.weights[i * kMaxWindowsPerPlane + j];
      force += weight * data.sin_psi[i] * used_torque_[data.joints[i]];  // amplitude_jacobian()
      coverage += weight;
    }
    w.force = force;
    w.coverage = coverage * joints_inv;
    w.presence = std::min(1.0, w.coverage / window_length);
    if (by_region) {
      // The window takes the mode of the region holding most of its weight (off the body: the
      // end region it is entering or leaving).
      std::array<double, kMaxBodyRegions> region_weight{};
      for (std::size_t i = 0; i < joint_count; ++i)
        region_weight[static_cast<std::size_t>(data.joint_region[i])] += data.weights[i * kMaxWindowsPerPlane + j];
      int home = 0.5 * (w.s_left + w.s_right) < 0.5 ? 0 : region_count - 1;
      double best = 1e-9;
      for (int r = 0; r < region_count; ++r) {
        if (region_weight[static_cast<std::size_t>(r)] > best) {
          best = region_weight[static_cast<std::size_t>(r)];
          home = r;
        }
      }
      home_region[j] = home;
      w.mode = data.regions[static_cast<std::size_t>(home)].mode;
    }
    if (dt_integrate <= 0.0) continue;

    // Calibrating: the strategy's resting mode (NC for ds, PDC for ds_pdc), so the offset is what
    // that mode shows on open ground.
    const ComplianceMode mode = calibrating_ ? initial_mode(params_.strategy) : w.mode;
    const AmplitudeState next = admittance_step(gains, gait.amplitude, force, dt_integrate, mode, {w.amplitude, w.rate},
                                                p.amplitude_min, p.amplitude_max);
    w.amplitude = next.amplitude;
    w.rate = next.rate;
    if (calibrating_) {
      data.calibration.add(w.amplitude - gait.amplitude, w.presence);
      continue;
    }
    if (by_region) continue;
    // Paper eq. 7 for a window on the body (presence 1); see Window::presence.
    w.absition +=
        dt_integrate * w.presence *
        absition_rate(rule, w.mode, w.amplitude - gait.amplitude - data.friction_offset, gait.amplitude, lower, upper);
    w.mode = mode_for(params_.strategy, w.mode, w.absition, lower, upper, rule);
  }

  std::array<double, kMaxBodyRegions> region_sum{}, measured_num{}, measured_den{};
  const bool measured = params_.absition_source == AbsitionSource::kMeasured && angles != nullptr;
  for (std::size_t i = 0; i < joint_count; ++i) {
    double amplitude = 0.0;
    const double* row = &data.weights[i * kMaxWindowsPerPlane];
    for (std::size_t j = 0; j < window_count; ++j) amplitude += row[j] * data.windows[j].amplitude;
    setpoints_[data.joints[i]] = gait.offset + amplitude * data.sin_psi[i];  // serpenoid_angle()
    const auto r = static_cast<std::size_t>(data.joint_region[i]);
    region_sum[r] += amplitude - gait.amplitude;
    if (measured) {  // least squares of theta_i - kappa = A sin(psi_i) over the region
      measured_num[r] += ((*angles)[data.joints[i]] - gait.offset) * data.sin_psi[i];
      measured_den[r] += data.sin_psi[i] * data.sin_psi[i];
    }
  }
  // Region bookkeeping (eq. 7 per region: the local amplitude A(s) the joints of the region carry).
  for (int r = 0; r < region_count; ++r) {
    BodyRegion& region = data.regions[static_cast<std::size_t>(r)];
    const int joints = data.region_joints[static_cast<std::size_t>(r)];
    if (measured) {
      // A region whose joints all sit near wave nodes says little about its amplitude: keep the
      // last estimate until the wave has moved on (sum sin^2 >= 0.25, one joint at 30 degrees).
      if (measured_den[static_cast<std::size_t>(r)] >= 0.25)
        region.deviation =
            measured_num[static_cast<std::size_t>(r)] / measured_den[static_cast<std::size_t>(r)] - gait.amplitude;
    } else {
      region.deviation = joints > 0 ? region_sum[static_cast<std::size_t>(r)] / static_cast<double>(joints) : 0.0;
    }
    if (dt_integrate <= 0.0 || joints == 0) continue;
    if (calibrating_) {
      region.calibration.add(region.deviation, 1.0);
      continue;
    }
    region.absition += dt_integrate * absition_rate(rule, region.mode, region.deviation - region.friction_offset,
                                                    gait.amplitude, lower, upper);
    region.mode = mode_for(params_.strategy, region.mode, region.absition, lower, upper, rule);
  }
  if (!by_region) return;
  // Windows show their region's state after this step (as in the window frame, the mode shown is
  // the one the next step applies).
  for (std::size_t j = 0; j < window_count; ++j) {
    const BodyRegion& region = data.regions[static_cast<std::size_t>(home_region[j])];
    data.windows[j].mode = region.mode;
    data.windows[j].absition = region.absition;
  }
}

void DirectionalComplianceController::set_friction_offset(Plane plane, double offset) {
  PlaneData& data = planes_[index(plane)];
  data.friction_offset = offset;
  for (BodyRegion& r : data.regions) r.friction_offset = offset;
}

void DirectionalComplianceController::set_strategy(Strategy strategy) {
  params_.strategy = strategy;
  const ComplianceMode fixed = initial_mode(strategy);
  for (PlaneData& data : planes_) {
    for (std::size_t j = 0; j < data.windows.size(); ++j) data.windows[j].mode = fixed;
    for (BodyRegion& r : data.regions) r.mode = fixed;
  }
}

std::vector<ParameterError> DirectionalComplianceController::set_gait(Plane plane, const GaitParams& gait) {
  ControllerParams candidate = params_;
  candidate.plane(plane).gait = gait;
  auto errors = validate(candidate);
  if (!errors.empty()) return errors;
  const GaitParams old = params_.plane(plane).gait;
  params_ = candidate;
  transitioning_ = transitioning_ || gait.amplitude != old.amplitude || gait.offset != old.offset ||
                   gait.spatial_frequency != old.spatial_frequency || gait.phase != old.phase ||
                   gait.temporal_frequency != old.temporal_frequency;
  if (gait.spatial_frequency != old.spatial_frequency || gait.phase != old.phase) {
    PlaneData& data = planes_[index(plane)];
    data.windows.configure(gait.spatial_frequency, gait.phase, params_.window_slope, params_.window_margin,
                           params_.centralised);
    update_spatial_terms(plane);
  }
  return errors;
}

void DirectionalComplianceController::begin_friction_calibration() {
  for (PlaneData& data : planes_) {
    data.calibration.reset();
    for (BodyRegion& r : data.regions) r.calibration.reset();
  }
  calibrating_ = true;
}

bool DirectionalComplianceController::end_friction_calibration() {
  calibrating_ = false;
  bool any = false;
  for (PlaneData& data : planes_) {
    if (!data.enabled || !data.calibration.has_samples()) continue;
    data.friction_offset = data.calibration.offset();
    any = true;
    for (std::size_t j = 0; j < data.windows.size(); ++j) {
      data.windows[j].absition = 0.0;
      data.windows[j].mode = initial_mode(params_.strategy);
    }
    for (BodyRegion& r : data.regions) {
      if (r.calibration.has_samples()) r.friction_offset = r.calibration.offset();
      r.absition = 0.0;
      r.mode = initial_mode(params_.strategy);
    }
  }
  return any;
}

bool StartupCalibration::begin_if_due(DirectionalComplianceController& controller, double time) {
  if (duration_ <= 0.0 || started_) return false;
  controller.begin_friction_calibration();
  end_ = time + duration_;
  started_ = true;
  return true;
}

bool StartupCalibration::end_if_due(DirectionalComplianceController& controller, double time) {
  if (!started_ || finished_ || !controller.calibrating() || time < end_) return false;
  controller.end_friction_calibration();
  finished_ = true;
  return true;
}

}  // namespace snake_dc::controller
