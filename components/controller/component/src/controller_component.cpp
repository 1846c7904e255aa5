#include "snake_dc/controller/controller_component.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "controller_endpoints.hpp"
#include "snake_dc/controller/joint_state_step.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/rate_loop.hpp"
#include "snake_dc/runtime/steady_clock.hpp"
#include "snake_dc/runtime/time_conversions.hpp"

namespace snake_dc::controller {

using namespace snake_dc::runtime;
using controller::Plane;

ControllerComponent::ControllerComponent(Options options)
    : LifecycleNode(std::move(options), declare_controller_parameters()) {
  serve();
}

ControllerComponent::~ControllerComponent() { stop(); }

CallbackReturn ControllerComponent::on_configure(const Parameters& p) {
  ControllerSetup setup;
  try {
    setup = controller_setup_from(p);
  } catch (const std::exception& e) {
    set_error(e.what());
    return CallbackReturn::kFailure;
  }
  state_timeout_ = setup.settings.state_timeout;
  auto endpoints = std::make_unique<Endpoints>(*this);
  const auto n = static_cast<std::size_t>(setup.params.module_count);
  endpoints->state_msg.position_setpoints().resize(n);
  endpoints->state_msg.external_torque().resize(n);
  ControllerLoop::Log log;
  log.info = [this](const std::string& line) { log_info(line); };
  log.warn = [this](const std::string& line) { log_warn(line); };
  log.error = [this](const std::string& line) { log_error(line); };
  {
    std::lock_guard<std::mutex> lock(mutex_);
    loop_ = std::make_unique<ControllerLoop>(setup, std::move(log), fqn());
    joy_mapping_ = setup.joy;
    teleop_limits_ = setup.settings.teleop;
    endpoints_ = std::move(endpoints);
  }
  // Readers are created outside mutex_: creating one matches the writers of this process, and a
  // writer that delivers intra-process meanwhile runs our callback, which waits for mutex_ while
  // holding Fast DDS locks the creation needs (a deadlock seen once under load, composed).
  endpoints_->joint_states = std::make_unique<Subscription<sensor_msgs::msg::JointStatePubSubType>>(
      participant(), topic_to_dds(resolve("joint_states")), QosProfile::sensor_data(),
      [this](const sensor_msgs::msg::JointState& js, const auto&) { on_joint_state(js); });
  endpoints_->gait = std::make_unique<Subscription<snake_msgs::msg::GaitCommandPubSubType>>(
      participant(), topic_to_dds(resolve("gait")), QosProfile::latched(),
      [this](const snake_msgs::msg::GaitCommand& g, const auto&) { on_gait_command(g); });
  endpoints_->cmd_vel = std::make_unique<Subscription<geometry_msgs::msg::TwistPubSubType>>(
      participant(), topic_to_dds(resolve("cmd_vel")), QosProfile::sensor_data(),
      [this](const geometry_msgs::msg::Twist& t, const auto&) {
        on_teleop_command({t.linear().x(), t.linear().y(), t.angular().z()});
      });
  endpoints_->joy = std::make_unique<Subscription<sensor_msgs::msg::JoyPubSubType>>(
      participant(), topic_to_dds(resolve("joy")), QosProfile::sensor_data(),
      [this](const sensor_msgs::msg::Joy& j, const auto&) {
        const auto c = controller::joy_command(joy_mapping_, teleop_limits_, j.axes().data(), j.axes().size(),
                                               j.buttons().data(), j.buttons().size());
        if (c) on_teleop_command(*c);
      });
  odometry_ = std::make_unique<OdometryPublisher>(
      participant(), [this](const std::string& name) { return resolve(name); }, setup.settings.odometry_period,
      setup.settings.odometry);
  TraverseServer::Hooks hooks;
  hooks.why_not_ready = [this] { return why_traverse_cannot_start(); };
  hooks.now_ns = [this] { return now_ns(); };
  hooks.log = [this](const std::string& line) { log_info(line); };
  traverse_ = std::make_unique<TraverseServer>(participant(), resolve("traverse"), setup.settings.traverse,
                                               setup.settings.teleop, setup.settings.traverse_feedback_period,
                                               std::move(hooks));
  goal_pose_tolerance_ = setup.settings.traverse.goal_pose_tolerance;
  rejected_goal_poses_ = 0;
  // Best effort: matches RViz's reliable "2D Goal Pose" and Foxglove's publish tools alike.
  endpoints_->goal_pose = std::make_unique<Subscription<geometry_msgs::msg::PoseStampedPubSubType>>(
      participant(), topic_to_dds(resolve("goal_pose")), QosProfile::sensor_data(),
      [this](const geometry_msgs::msg::PoseStamped& m, const auto&) { on_goal_pose(m); });
  watchdog_ = std::make_unique<RateLoop>(0.01, [this](double) { watchdog_tick(); });
  return CallbackReturn::kSuccess;
}

void ControllerComponent::on_gait_command(const snake_msgs::msg::GaitCommand& g) {
  std::lock_guard<std::mutex> guard(mutex_);
  if (!loop_) return;
  const auto strategy = controller::strategy_from_string(g.strategy());
  if (!g.strategy().empty() && !strategy) {
    log_error("gait command refused: strategy '" + g.strategy() + "' is not one of " +
              std::string(controller::strategy_names()));
    return;
  }
  if (g.planar() != loop_->core().params().planar)
    log_warn("gait command: planar cannot change while configured (reconfigure); ignoring the flag");
  auto gait = [](const snake_msgs::msg::PlaneGait& m) {
    return controller::GaitParams{m.amplitude(), m.spatial_frequency(), m.temporal_frequency(), m.offset(), m.phase()};
  };
  if (const auto why = loop_->apply_gait_command(strategy, gait(g.lateral()), gait(g.dorsal())); !why.empty()) {
    log_error("gait command refused: " + why);
    return;
  }
  log_info("gait command applied (strategy " + std::string(controller::to_string(loop_->core().params().strategy)) +
           ")");
}

std::string ControllerComponent::on_live_parameters(const std::map<std::string, ParameterValue>& changes) {
  std::lock_guard<std::mutex> guard(mutex_);
  if (!loop_) return "the controller core is not built";
  if (std::string why = loop_->apply_live_parameters(changes); !why.empty()) return why;
  log_info("parameters applied live (strategy " + std::string(controller::to_string(loop_->core().params().strategy)) +
           ")");
  return {};
}

void ControllerComponent::on_teleop_command(const controller::TeleopCommand& command) {
  std::lock_guard<std::mutex> guard(mutex_);
  if (!loop_ || state() != State::kActive) return;  // taken only while active
  if (traverse_ && traverse_->running()) {
    loop_->count_rejected_command("a Traverse goal is running (cancel it first)");
    return;
  }
  if (!loop_->take_teleop_command(command).clamped) return;
  const double now = steady_seconds();
  if (now - last_clamp_warning_ < 1.0) return;  // at most once a second: a joystick sends 20 a second
  last_clamp_warning_ = now;
  char limits[96];
  std::snprintf(limits, sizeof limits, "max_linear = %g m/s, max_angular = %g rad/s", teleop_limits_.max_linear,
                teleop_limits_.max_angular);
  log_warn("cmd_vel clamped to " + std::string(limits) + " (" + std::to_string(loop_->clamped_commands()) + " so far)");
}

std::uint32_t ControllerComponent::rejected_cmd_vel() const {
  std::lock_guard<std::mutex> guard(mutex_);
  return loop_ ? loop_->rejected_commands() : 0;
}

std::uint32_t ControllerComponent::clamped_cmd_vel() const {
  std::lock_guard<std::mutex> guard(mutex_);
  return loop_ ? loop_->clamped_commands() : 0;
}

void ControllerComponent::on_goal_pose(const geometry_msgs::msg::PoseStamped& m) {
  // Not under mutex_: the server's acceptance takes it (why_traverse_cannot_start).
  const auto& p = m.pose().position();
  std::string why;
  if (m.header().frame_id() != "odom")
    why = "frame '" + m.header().frame_id() + "' is not odom (the controller knows no other frame)";
  else if (!std::isfinite(p.x()) || !std::isfinite(p.y()))
    why = "a non-finite position";
  else if (traverse_)
    why = traverse_->submit({{p.x(), p.y()}, false, goal_pose_tolerance_, 0.0});
  if (why.empty()) return;
  ++rejected_goal_poses_;
  log_warn("goal_pose refused: " + why);
}

std::string ControllerComponent::why_traverse_cannot_start() const {
  std::lock_guard<std::mutex> guard(mutex_);
  if (!loop_ || state() != State::kActive) return "the controller is not active";
  if (!odometry_ || !odometry_->pose()) return "no odometry: " + (odometry_ ? odometry_->problem() : std::string("-"));
  return "";
}

void ControllerComponent::report_diagnostics(DiagnosticReport& report) const {
  report.add("rejected_joint_states", rejected_.load());
  report.add("ignored_joint_states", ignored_.load());
  std::unique_lock<std::mutex> lock(mutex_);
  report.add("rejected_cmd_vel", loop_ ? loop_->rejected_commands() : 0u);
  report.add("clamped_cmd_vel", loop_ ? loop_->clamped_commands() : 0u);
  report.add("rejected_goal_poses", rejected_goal_poses_.load());
  if (loop_) {
    report.add("strategy", std::string(controller::to_string(loop_->core().params().strategy)));
    report.add("gait", loop_->gait_name().empty() ? "(parameters)" : loop_->gait_name());
    report.add("teleop", loop_->teleop() ? controller::to_string(loop_->teleop()->motion()) : "off");
  }
  if (odometry_) {
    const std::string problem = odometry_->problem();
    report.add("odometry", problem.empty() ? "running" : problem);
    report.add("external_poses", odometry_->external_poses());
    report.add("rejected_external_poses", odometry_->rejected_external_poses());
  }
  if (traverse_) {
    report.add("traverse", traverse_->running() ? "running" : "idle");
    report.add("traverse_goals_accepted", traverse_->accepted());
    report.add("traverse_goals_refused", traverse_->refused());
  }
  if (holding_) report.raise(DiagnosticReport::Level::kWarn, "holding: no valid joint state");
}

void ControllerComponent::watchdog_tick() {
  if (state() != State::kActive || holding_) return;
  if (steady_seconds() - last_state_wall_.load() <= state_timeout_) return;
  holding_ = true;
  log_warn("no valid joint state for " + std::to_string(state_timeout_) + " s: holding (the HAL holds the modules)");
  std::unique_lock<std::mutex> lock(mutex_);
  if (!endpoints_) return;
  auto st = endpoints_->state_msg;
  st.holding(true);
  st.rejected_joint_states(rejected_.load());
  auto* publisher = &endpoints_->state;
  lock.unlock();
  // Outside the lock, as everywhere: an in-process subscriber gets the sample inside publish().
  // endpoints_ outlives this loop (release() stops the watchdog first).
  publisher->publish(st);
}

CallbackReturn ControllerComponent::on_activate() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (loop_) loop_->resync();
  last_state_wall_ = steady_seconds();
  holding_ = false;
  return CallbackReturn::kSuccess;
}

CallbackReturn ControllerComponent::on_deactivate() {
  std::lock_guard<std::mutex> lock(mutex_);  // a step in progress finishes first
  if (traverse_) traverse_->stop("the controller was deactivated");
  return CallbackReturn::kSuccess;
}

void ControllerComponent::release() {
  watchdog_.reset();                              // stops and joins
  if (endpoints_) endpoints_->goal_pose.reset();  // its callback uses traverse_
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (traverse_) traverse_->stop("the controller was cleaned up");
  }
  traverse_.reset();  // before the odometry its hooks read
  odometry_.reset();
  std::unique_ptr<Endpoints> endpoints;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    endpoints = std::move(endpoints_);
    loop_.reset();
  }
  endpoints.reset();  // outside the lock: a running callback may be waiting for it
}

}  // namespace snake_dc::controller
