// The controller component's loop: per joint state, its stamp taken, one control step
// (update(): Traverse, teleop, the core, the calibration), the outputs filled and published.
// Everything here runs under mutex_ but the publishing.
#include <cmath>

#include "controller_endpoints.hpp"
#include "snake_dc/controller/controller_component.hpp"
#include "snake_dc/controller/joint_state_step.hpp"
#include "snake_dc/runtime/steady_clock.hpp"
#include "snake_dc/runtime/time_conversions.hpp"

namespace snake_dc::controller {

using controller::Plane;

namespace {

void fill_plane(const controller::DirectionalComplianceController& core, Plane plane,
                snake_msgs::msg::PlaneState& out) {
  const auto& windows = core.windows(plane);
  out.friction_offset(core.friction_offset(plane));
  out.windows().resize(windows.size());
  const double a0 = core.params().plane(plane).gait.amplitude;
  for (std::size_t j = 0; j < windows.size(); ++j) {
    const auto& w = windows[j];
    auto& m = out.windows()[j];
    m.id(w.id);
    m.s_left(w.s_left);
    m.s_right(w.s_right);
    m.nominal_amplitude(a0);
    m.amplitude(w.amplitude);
    m.amplitude_rate(w.rate);
    m.force(w.force);
    m.absition(w.absition);
    m.mode(static_cast<std::uint8_t>(w.mode));
  }
  out.absition_frame(std::string(controller::to_string(core.params().absition_frame)));
  out.regions().resize(windows.size() > 0 ? static_cast<std::size_t>(core.region_count()) : 0);
  for (std::size_t r = 0; r < out.regions().size(); ++r) {
    const controller::BodyRegion& region = core.region(plane, static_cast<int>(r));
    auto& m = out.regions()[r];
    m.s_begin(static_cast<double>(r) / core.region_count());
    m.s_end(static_cast<double>(r + 1) / core.region_count());
    m.deviation(region.deviation);
    m.friction_offset(region.friction_offset);
    m.absition(region.absition);
    m.mode(static_cast<std::uint8_t>(region.mode));
  }
}

}  // namespace

void ControllerComponent::on_joint_state(const sensor_msgs::msg::JointState& js) {
  std::unique_lock<std::mutex> guard(mutex_);
  if (!core_ || state() != State::kActive) {
    ++ignored_;
    return;
  }
  double gait_time = 0.0;
  if (!take_stamp(js, gait_time) || !update(gait_time, js)) {
    ++rejected_;
    return;
  }
  fill_outputs(js, gait_time);
  guard.unlock();
  // Publish outside the lock: an in-process HAL answers synchronously.
  endpoints_->commands.publish(endpoints_->command_msg);
  endpoints_->state.publish(endpoints_->state_msg);
}

bool ControllerComponent::take_stamp(const sensor_msgs::msg::JointState& js, double& gait_time) {
  const auto n_modules = static_cast<std::size_t>(core_->params().module_count);
  bool ok = js.position().size() == n_modules && js.effort().size() == n_modules;
  for (std::size_t i = 0; ok && i < n_modules; ++i)
    ok = std::isfinite(js.position()[i]) && std::isfinite(js.effort()[i]);
  const double stamp = to_seconds(js.header().stamp());
  // A stamp earlier than the last step, or far ahead of it, is refused (and does not count as a
  // live state): one hostile future stamp would otherwise move the gait clock and make every
  // real state "from the past". After activation or a hold any jump is taken.
  if (ok && !resync_ && !holding_) {
    const double ahead = stamp - gait_offset_ - last_gait_time_;
    ok = std::isfinite(stamp) && ahead >= 0.0 && ahead <= max_stamp_step_;
  }
  if (!ok) return false;
  last_state_wall_ = steady_seconds();
  if (holding_.exchange(false)) log_info("joint states are back: resuming");
  if (resync_) {  // resume the gait clock where it stopped
    gait_offset_ = stamp - last_gait_time_;
    resync_ = false;
  }
  gait_time = stamp - gait_offset_;
  return true;
}

bool ControllerComponent::update(double gait_time, const sensor_msgs::msg::JointState& js) {
  if (traverse_ && traverse_->running()) {  // no pose copy on steps without a goal
    for (int r = 0; r < core_->region_count(); ++r) {
      lateral_modes_[static_cast<std::size_t>(r)] = static_cast<std::uint8_t>(core_->region(Plane::kLateral, r).mode);
      dorsal_modes_[static_cast<std::size_t>(r)] = static_cast<std::uint8_t>(core_->region(Plane::kDorsal, r).mode);
    }
    if (const auto c = traverse_->step(odometry_->pose(), lateral_modes_, dorsal_modes_)) take_teleop_command(*c);
  }
  if (teleop_) drive_teleop(gait_time);
  Endpoints& e = *endpoints_;
  const controller::JointStateStepResult step = controller::step_from_joint_state(
      *core_, calibration_, gait_time, js.position().data(), js.effort().data(), e.angles, e.torques);
  if (step.calibration_began)
    log_info("friction calibration for " + std::to_string(calibration_.duration()) + " s of gait");
  if (step.status != controller::StepStatus::kOk) return false;
  last_gait_time_ = gait_time;
  if (step.calibration_ended) {
    log_info("friction offset: lateral " + std::to_string(core_->friction_offset(Plane::kLateral)) + " rad, dorsal " +
             std::to_string(core_->friction_offset(Plane::kDorsal)) + " rad");
    if (!calibration_file_.empty()) {
      try {
        write_friction_offsets(calibration_file_, *core_, fqn());
      } catch (const std::exception& ex) {
        log_error(ex.what());
      }
    }
  }
  return true;
}

void ControllerComponent::fill_outputs(const sensor_msgs::msg::JointState& js, double gait_time) {
  Endpoints& e = *endpoints_;
  auto& cmd = e.command_msg;
  cmd.header(js.header());
  cmd.name(js.name());
  cmd.position().assign(core_->setpoints().data(), core_->setpoints().data() + core_->setpoints().size());
  auto& st = e.state_msg;
  st.header(js.header());
  st.strategy(std::string(controller::to_string(core_->params().strategy)) +
              (core_->calibrating() ? " (calibrating)" : ""));
  st.gait_time(gait_time);
  st.holding(false);
  st.rejected_joint_states(rejected_.load());
  st.gait(gait_name_);
  st.teleop_motion(teleop_ ? controller::to_string(teleop_->motion()) : "");
  st.rejected_cmd_vel(rejected_cmd_vel_.load());
  fill_plane(*core_, Plane::kLateral, st.lateral());
  fill_plane(*core_, Plane::kDorsal, st.dorsal());
  for (std::size_t i = 0; i < st.position_setpoints().size(); ++i) {
    st.position_setpoints()[i] = core_->setpoints()[static_cast<Eigen::Index>(i)];
    st.external_torque()[i] = core_->used_torque()[static_cast<Eigen::Index>(i)];
  }
}

}  // namespace snake_dc::controller
