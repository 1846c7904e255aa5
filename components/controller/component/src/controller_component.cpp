#include "snake_dc/controller/controller_component.hpp"

#include <chrono>
#include <cmath>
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
  const controller::ControllerParams& params = setup.params;
  calibration_file_ = setup.settings.friction_calibration == "startup" ? setup.settings.calibration_file : "";
  state_timeout_ = setup.settings.state_timeout;
  max_stamp_step_ = setup.settings.max_stamp_step;
  auto endpoints = std::make_unique<Endpoints>(*this);
  const auto n = static_cast<Eigen::Index>(params.module_count);
  endpoints->angles = Eigen::VectorXd::Zero(n);
  endpoints->torques = Eigen::VectorXd::Zero(n);
  endpoints->state_msg.position_setpoints().resize(static_cast<std::size_t>(n));
  endpoints->state_msg.external_torque().resize(static_cast<std::size_t>(n));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    core_ = make_controller_core(setup);
    lateral_modes_.assign(static_cast<std::size_t>(core_->region_count()), 0);
    dorsal_modes_.assign(static_cast<std::size_t>(core_->region_count()), 0);
    calibration_ = controller::StartupCalibration(setup.calibration_duration);
    gaits_ = setup.gaits;
    gait_name_ = setup.settings.gait;
    teleop_params_ = setup.settings.teleop;
    joy_mapping_ = setup.joy;
    sidewind_gait_ = setup.sidewind_gait;
    turn_gait_ = setup.turn_gait;
    teleop_.reset();
    rejected_cmd_vel_ = 0;
    clamped_cmd_vel_ = 0;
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
      [this](const snake_msgs::msg::GaitCommand& g, const auto&) {
        std::lock_guard<std::mutex> guard(mutex_);
        if (!core_) return;
        const auto strategy = controller::strategy_from_string(g.strategy());
        if (!g.strategy().empty() && !strategy) {
          log_error("gait command refused: strategy '" + g.strategy() + "' is not one of " +
                    std::string(controller::strategy_names()));
          return;
        }
        if (g.planar() != core_->params().planar)
          log_warn("gait command: planar cannot change while configured (reconfigure); ignoring the flag");
        auto gait = [](const snake_msgs::msg::PlaneGait& m) {
          return controller::GaitParams{m.amplitude(), m.spatial_frequency(), m.temporal_frequency(), m.offset(),
                                        m.phase()};
        };
        if (const auto why = apply_gait(strategy, gait(g.lateral()), gait(g.dorsal())); !why.empty()) {
          log_error("gait command refused: " + why);
          return;
        }
        end_teleop("a gait command");
        gait_name_.clear();
        log_info("gait command applied (strategy " + std::string(controller::to_string(core_->params().strategy)) +
                 ")");
      });
  endpoints_->cmd_vel = std::make_unique<Subscription<geometry_msgs::msg::TwistPubSubType>>(
      participant(), topic_to_dds(resolve("cmd_vel")), QosProfile::sensor_data(),
      [this](const geometry_msgs::msg::Twist& t, const auto&) {
        on_teleop_command({t.linear().x(), t.linear().y(), t.angular().z()});
      });
  endpoints_->joy = std::make_unique<Subscription<sensor_msgs::msg::JoyPubSubType>>(
      participant(), topic_to_dds(resolve("joy")), QosProfile::sensor_data(),
      [this](const sensor_msgs::msg::Joy& j, const auto&) {
        const auto c = controller::joy_command(joy_mapping_, teleop_params_, j.axes().data(), j.axes().size(),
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

std::string ControllerComponent::apply_gait(std::optional<controller::Strategy> strategy,
                                            const controller::GaitParams& lateral,
                                            const controller::GaitParams& dorsal) {
  // Check both planes before changing either: a refused command changes nothing.
  controller::ControllerParams trial = core_->params();
  trial.lateral.gait = lateral;
  if (!trial.planar) trial.dorsal.gait = dorsal;
  std::string why;
  for (const auto& e : controller::validate(trial)) why += (why.empty() ? "" : "; ") + e.parameter + ": " + e.message;
  if (!why.empty()) return why;
  core_->set_gait(Plane::kLateral, lateral);
  if (!trial.planar) core_->set_gait(Plane::kDorsal, dorsal);
  if (strategy) core_->set_strategy(*strategy);
  return {};
}

std::string ControllerComponent::on_live_parameters(const std::map<std::string, ParameterValue>& changes) {
  std::lock_guard<std::mutex> guard(mutex_);
  if (!core_) return "the controller core is not built";
  ControllerSettings settings;
  settings.core = core_->params();
  try {
    controller_parameter_table().apply_live(changes, settings);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  const bool gait_named = settings.gait != gait_name_;
  if (gait_named && !settings.gait.empty()) {
    const controller::NamedGait* gait = gaits_.find(settings.gait);
    if (!gait) return "unknown gait '" + settings.gait + "' (known: " + gaits_.names() + ")";
    if (const std::string why = controller::why_not_runnable(*gait, settings.core); !why.empty()) return why;
    settings.core = controller::with_gait(settings.core, *gait);
  }
  // Only a changed strategy resets the windows' modes (as a GaitCommand naming one does).
  std::optional<controller::Strategy> strategy;
  if (settings.core.strategy != core_->params().strategy) strategy = settings.core.strategy;
  const controller::GaitParams& lateral = settings.core.lateral.gait;
  const controller::GaitParams& dorsal = settings.core.dorsal.gait;
  if (const auto why = apply_gait(strategy, lateral, dorsal); !why.empty()) return why;
  end_teleop("a parameter change");
  // The name stays only while the planes are the named gait's (a live amplitude makes it another).
  const controller::NamedGait* named = settings.gait.empty() ? nullptr : gaits_.find(settings.gait);
  gait_name_ = named && controller::runs(core_->params(), *named) ? settings.gait : "";
  log_info("parameters applied live (strategy " + std::string(controller::to_string(core_->params().strategy)) + ")");
  return {};
}

void ControllerComponent::on_teleop_command(const controller::TeleopCommand& command) {
  std::lock_guard<std::mutex> guard(mutex_);
  if (!core_ || state() != State::kActive) return;  // taken only while active
  if (traverse_ && traverse_->running()) {
    if (rejected_cmd_vel_++ == 0) log_warn("cmd_vel refused: a Traverse goal is running (cancel it first)");
    return;
  }
  take_teleop_command(command);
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
  if (!core_ || state() != State::kActive) return "the controller is not active";
  if (!odometry_ || !odometry_->pose()) return "no odometry: " + (odometry_ ? odometry_->problem() : std::string("-"));
  return "";
}

void ControllerComponent::take_teleop_command(const controller::TeleopCommand& command) {
  if (!teleop_) {
    controller::NamedGait forward;
    forward.name = gait_name_;
    forward.lateral = core_->params().lateral.gait;
    forward.dorsal = core_->params().dorsal.gait;
    teleop_ = std::make_unique<controller::Teleop>(teleop_params_, forward, sidewind_gait_, turn_gait_);
  }
  const std::string why = teleop_->command(last_gait_time_, command);
  if (!why.empty()) {
    if (rejected_cmd_vel_++ == 0 || !started_teleop_) log_warn("cmd_vel refused: " + why);
    return;
  }
  if (!started_teleop_) log_info("cmd_vel: teleoperation drives the gait (a GaitCommand or gait parameter ends it)");
  started_teleop_ = true;
  if (teleop_->clamped()) {
    ++clamped_cmd_vel_;
    const double now = steady_seconds();
    if (now - last_clamp_warning_ >= 1.0) {  // at most once a second: a joystick sends 20 a second
      last_clamp_warning_ = now;
      char limits[96];
      std::snprintf(limits, sizeof limits, "max_linear = %g m/s, max_angular = %g rad/s", teleop_params_.max_linear,
                    teleop_params_.max_angular);
      log_warn("cmd_vel clamped to " + std::string(limits) + " (" + std::to_string(clamped_cmd_vel_.load()) +
               " so far)");
    }
  }
}

void ControllerComponent::drive_teleop(double gait_time) {
  const controller::Teleop::Output out = teleop_->update(gait_time, gait_time - last_gait_time_);
  const auto& now = core_->params();
  if (out.lateral == now.lateral.gait && (now.planar || out.dorsal == now.dorsal.gait)) return;
  if (const std::string why = apply_gait(std::nullopt, out.lateral, out.dorsal); !why.empty()) {
    log_error("teleop gait refused: " + why + "; teleoperation ends");
    teleop_.reset();
  }
}

void ControllerComponent::end_teleop(const std::string& by) {
  if (!teleop_) return;
  teleop_.reset();
  started_teleop_ = false;
  log_info(by + " ends teleoperation");
}

void ControllerComponent::report_diagnostics(DiagnosticReport& report) const {
  report.add("rejected_joint_states", rejected_.load());
  report.add("ignored_joint_states", ignored_.load());
  report.add("rejected_cmd_vel", rejected_cmd_vel_.load());
  report.add("clamped_cmd_vel", clamped_cmd_vel_.load());
  report.add("rejected_goal_poses", rejected_goal_poses_.load());
  std::lock_guard<std::mutex> lock(mutex_);
  if (core_) {
    report.add("strategy", std::string(controller::to_string(core_->params().strategy)));
    report.add("gait", gait_name_.empty() ? "(parameters)" : gait_name_);
    report.add("teleop", teleop_ ? controller::to_string(teleop_->motion()) : "off");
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
  resync_ = true;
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
    core_.reset();
  }
  endpoints.reset();  // outside the lock: a running callback may be waiting for it
}

}  // namespace snake_dc::controller
