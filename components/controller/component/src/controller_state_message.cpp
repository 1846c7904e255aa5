// The controller component's loop on DDS: per joint state, ControllerLoop's step (with the
// Traverse goal's command), then joint_commands and controller_state filled from it and
// published. Everything here runs under mutex_ but the publishing.
#include <cmath>

#include "controller_endpoints.hpp"
#include "snake_dc/controller/controller_component.hpp"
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
  if (!loop_ || state() != State::kActive) {
    ++ignored_;
    return;
  }
  const std::optional<double> gait_time =
      loop_->take_joint_state(to_seconds(js.header().stamp()), js.position().data(), js.position().size(),
                              js.effort().data(), js.effort().size(), holding_);
  if (!gait_time) {
    ++rejected_;
    return;
  }
  last_state_wall_ = steady_seconds();
  if (holding_.exchange(false)) log_info("joint states are back: resuming");
  std::optional<controller::TeleopCommand> goal_command;
  if (traverse_ && traverse_->running())  // no pose copy on steps without a goal
    goal_command =
        traverse_->step(odometry_->pose(), loop_->region_modes(Plane::kLateral), loop_->region_modes(Plane::kDorsal));
  if (loop_->update(*gait_time, js.position().data(), js.effort().data(), goal_command) !=
      controller::StepStatus::kOk) {
    ++rejected_;
    return;
  }
  fill_outputs(js, *gait_time);
  // Publish outside the lock: an in-process HAL answers synchronously. Through the object taken
  // under it: release() moves endpoints_ out meanwhile, and the Endpoints live until this
  // callback's reader is gone (ThreadSanitizer, issue 46).
  Endpoints& e = *endpoints_;
  guard.unlock();
  e.commands.publish(e.command_msg);
  e.state.publish(e.state_msg);
}

void ControllerComponent::fill_outputs(const sensor_msgs::msg::JointState& js, double gait_time) {
  Endpoints& e = *endpoints_;
  const controller::DirectionalComplianceController& core = loop_->core();
  auto& cmd = e.command_msg;
  cmd.header(js.header());
  cmd.name(js.name());
  cmd.position().assign(core.setpoints().data(), core.setpoints().data() + core.setpoints().size());
  auto& st = e.state_msg;
  st.header(js.header());
  st.strategy(std::string(controller::to_string(core.params().strategy)) +
              (core.calibrating() ? " (calibrating)" : ""));
  st.gait_time(gait_time);
  st.holding(false);
  st.rejected_joint_states(rejected_.load());
  st.gait(loop_->gait_name());
  st.teleop_motion(loop_->teleop() ? controller::to_string(loop_->teleop()->motion()) : "");
  st.rejected_cmd_vel(loop_->rejected_commands());
  fill_plane(core, Plane::kLateral, st.lateral());
  fill_plane(core, Plane::kDorsal, st.dorsal());
  for (std::size_t i = 0; i < st.position_setpoints().size(); ++i) {
    st.position_setpoints()[i] = core.setpoints()[static_cast<Eigen::Index>(i)];
    st.external_torque()[i] = core.used_torque()[static_cast<Eigen::Index>(i)];
  }
}

}  // namespace snake_dc::controller
