#include "snake_dc/controller/controller_component.hpp"

#include "snake_dc/controller/joint_state_step.hpp"

#include <chrono>
#include <cmath>
#include <fstream>

#include "geometry_msgs/msg/TwistPubSubTypes.h"
#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "sensor_msgs/msg/JoyPubSubTypes.h"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/lifecycle_publisher.hpp"
#include "snake_dc/runtime/rate_loop.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/steady_clock.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/ControllerStatePubSubTypes.h"
#include "snake_msgs/msg/GaitCommandPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"

namespace snake_dc::controller {

using namespace snake_dc::runtime;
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

struct ControllerComponent::Endpoints {
  explicit Endpoints(ControllerComponent& c)
      : commands(c, topic_to_dds(c.resolve("joint_commands")), QosProfile::sensor_data()),
        state(c, topic_to_dds(c.resolve("controller_state")), QosProfile::sensor_data()) {}
  // Outputs only while active (a deactivated controller commands nothing).
  LifecyclePublisher<snake_msgs::msg::JointCommandPubSubType> commands;
  LifecyclePublisher<snake_msgs::msg::ControllerStatePubSubType> state;
  std::unique_ptr<Subscription<sensor_msgs::msg::JointStatePubSubType>> joint_states;
  std::unique_ptr<Subscription<snake_msgs::msg::GaitCommandPubSubType>> gait;
  std::unique_ptr<Subscription<geometry_msgs::msg::TwistPubSubType>> cmd_vel;
  std::unique_ptr<Subscription<sensor_msgs::msg::JoyPubSubType>> joy;
  snake_msgs::msg::JointCommand command_msg;
  snake_msgs::msg::ControllerState state_msg;
  Eigen::VectorXd angles, torques;
};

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
  calibration_file_ = setup.calibration_mode == "startup" ? setup.calibration_file : "";
  state_timeout_ = setup.state_timeout;
  max_stamp_step_ = setup.max_stamp_step;
  auto endpoints = std::make_unique<Endpoints>(*this);
  const auto n = static_cast<Eigen::Index>(params.module_count);
  endpoints->angles = Eigen::VectorXd::Zero(n);
  endpoints->torques = Eigen::VectorXd::Zero(n);
  endpoints->state_msg.position_setpoints().resize(static_cast<std::size_t>(n));
  endpoints->state_msg.external_torque().resize(static_cast<std::size_t>(n));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    core_ = make_controller_core(setup);
    calibration_ = controller::StartupCalibration(setup.calibration_duration);
    gaits_ = setup.gaits;
    gait_name_ = setup.gait;
    teleop_params_ = setup.teleop;
    joy_mapping_ = setup.joy;
    sidewind_gait_ = setup.sidewind_gait;
    turn_gait_ = setup.turn_gait;
    teleop_.reset();
    rejected_cmd_vel_ = 0;
    endpoints_ = std::move(endpoints);
  }
  // Readers are created outside mutex_: creating one matches the writers of this process, and a
  // writer that delivers intra-process meanwhile runs our callback, which waits for mutex_ while
  // holding Fast DDS locks the creation needs (a deadlock seen once under load, composed).
  endpoints_->joint_states = std::make_unique<Subscription<sensor_msgs::msg::JointStatePubSubType>>(
      participant(), topic_to_dds(resolve("joint_states")), QosProfile::sensor_data(),
      [this](const sensor_msgs::msg::JointState& js, const auto&) {
        std::unique_lock<std::mutex> guard(mutex_);
        if (!core_ || state() != State::kActive) {
          ++ignored_;
          return;
        }
        Endpoints& e = *endpoints_;
        const auto n_modules = static_cast<std::size_t>(core_->params().module_count);
        bool ok = js.position().size() == n_modules && js.effort().size() == n_modules;
        for (std::size_t i = 0; ok && i < n_modules; ++i)
          ok = std::isfinite(js.position()[i]) && std::isfinite(js.effort()[i]);
        const double stamp = to_seconds(js.header().stamp());
        // A stamp earlier than the last step, or far ahead of it, is refused (and does not count
        // as a live state): one hostile future stamp would otherwise move the gait clock and make
        // every real state "from the past". After activation or a hold any jump is taken.
        if (ok && !resync_ && !holding_) {
          const double ahead = stamp - gait_offset_ - last_gait_time_;
          ok = std::isfinite(stamp) && ahead >= 0.0 && ahead <= max_stamp_step_;
        }
        if (!ok) {
          ++rejected_;
          return;
        }
        last_state_wall_ = steady_seconds();
        if (holding_.exchange(false)) log_info("joint states are back: resuming");
        if (resync_) {  // resume the gait clock where it stopped
          gait_offset_ = stamp - last_gait_time_;
          resync_ = false;
        }
        const double gait_time = stamp - gait_offset_;
        if (traverse_ && traverse_->running()) {  // no pose copy or mode lists on steps without a goal
          std::vector<std::uint8_t> lateral_modes, dorsal_modes;
          for (int r = 0; r < core_->region_count(); ++r) {
            lateral_modes.push_back(static_cast<std::uint8_t>(core_->region(Plane::kLateral, r).mode));
            dorsal_modes.push_back(static_cast<std::uint8_t>(core_->region(Plane::kDorsal, r).mode));
          }
          if (const auto c = traverse_->step(odometry_->pose(), lateral_modes, dorsal_modes)) take_teleop_command(*c);
        }
        if (teleop_) drive_teleop(gait_time);
        const controller::JointStateStepResult step = controller::step_from_joint_state(
            *core_, calibration_, gait_time, js.position().data(), js.effort().data(), e.angles, e.torques);
        if (step.calibration_began)
          log_info("friction calibration for " + std::to_string(calibration_.duration()) + " s of gait");
        if (step.status != controller::StepStatus::kOk) {
          ++rejected_;
          return;
        }
        last_gait_time_ = gait_time;
        if (step.calibration_ended) {
          log_info("friction offset: lateral " + std::to_string(core_->friction_offset(Plane::kLateral)) +
                   " rad, dorsal " + std::to_string(core_->friction_offset(Plane::kDorsal)) + " rad");
          if (!calibration_file_.empty()) {
            try {
              write_friction_offsets(calibration_file_, *core_, fqn());
            } catch (const std::exception& ex) {
              log_error(ex.what());
            }
          }
        }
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
        for (std::size_t i = 0; i < n_modules; ++i) {
          st.position_setpoints()[i] = core_->setpoints()[static_cast<Eigen::Index>(i)];
          st.external_torque()[i] = core_->used_torque()[static_cast<Eigen::Index>(i)];
        }
        guard.unlock();
        // Publish outside the lock: an in-process HAL answers synchronously.
        e.commands.publish(cmd);
        e.state.publish(st);
      });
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
      participant(), [this](const std::string& name) { return resolve(name); }, setup.odometry_period, setup.odometry);
  TraverseServer::Hooks hooks;
  hooks.why_not_ready = [this] { return why_traverse_cannot_start(); };
  hooks.now_ns = [this] { return now_ns(); };
  hooks.log = [this](const std::string& line) { log_info(line); };
  traverse_ = std::make_unique<TraverseServer>(participant(), resolve("traverse"), setup.traverse, setup.teleop,
                                               setup.traverse_feedback_period, std::move(hooks));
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
  watchdog_.reset();  // stops and joins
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
