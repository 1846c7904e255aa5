#include "snake_dc/controller/controller_loop.hpp"

#include <cmath>

#include "snake_dc/controller/joint_state_step.hpp"

namespace snake_dc::controller {

ControllerLoop::ControllerLoop(const ControllerSetup& setup, Log log, std::string calibration_source)
    : log_(std::move(log)),
      core_(make_controller_core(setup)),
      calibration_(setup.calibration_duration),
      calibration_file_(setup.settings.friction_calibration == "startup" ? setup.settings.calibration_file : ""),
      calibration_source_(std::move(calibration_source)),
      gaits_(setup.gaits),
      gait_name_(setup.settings.gait),
      teleop_params_(setup.settings.teleop),
      sidewind_gait_(setup.sidewind_gait),
      turn_gait_(setup.turn_gait),
      max_stamp_step_(setup.settings.max_stamp_step),
      angles_(Eigen::VectorXd::Zero(setup.params.module_count)),
      torques_(Eigen::VectorXd::Zero(setup.params.module_count)),
      lateral_modes_(static_cast<std::size_t>(core_->region_count()), 0),
      dorsal_modes_(static_cast<std::size_t>(core_->region_count()), 0) {}

std::optional<double> ControllerLoop::take_joint_state(double stamp, const double* positions, std::size_t n_positions,
                                                       const double* efforts, std::size_t n_efforts, bool any_jump) {
  const auto n = static_cast<std::size_t>(core_->params().module_count);
  bool ok = n_positions == n && n_efforts == n;
  for (std::size_t i = 0; ok && i < n; ++i) ok = std::isfinite(positions[i]) && std::isfinite(efforts[i]);
  // A stamp earlier than the last step, or far ahead of it, is refused: one hostile future stamp
  // would otherwise move the gait clock and make every real state "from the past".
  if (ok && !resync_ && !any_jump) {
    const double ahead = stamp - gait_offset_ - last_gait_time_;
    ok = std::isfinite(stamp) && ahead >= 0.0 && ahead <= max_stamp_step_;
  }
  if (!ok) return std::nullopt;
  if (resync_) {  // resume the gait clock where it stopped
    gait_offset_ = stamp - last_gait_time_;
    resync_ = false;
  }
  return stamp - gait_offset_;
}

StepStatus ControllerLoop::update(double gait_time, const double* positions, const double* efforts,
                                  const std::optional<TeleopCommand>& goal_command) {
  if (goal_command) take_teleop_command(*goal_command);
  if (teleop_) drive_teleop(gait_time);
  const JointStateStepResult step =
      step_from_joint_state(*core_, calibration_, gait_time, positions, efforts, angles_, torques_);
  if (step.calibration_began)
    say(log_.info, "friction calibration for " + std::to_string(calibration_.duration()) + " s of gait");
  if (step.status != StepStatus::kOk) return step.status;
  last_gait_time_ = gait_time;
  if (step.calibration_ended) {
    say(log_.info, "friction offset: lateral " + std::to_string(core_->friction_offset(Plane::kLateral)) +
                       " rad, dorsal " + std::to_string(core_->friction_offset(Plane::kDorsal)) + " rad");
    if (!calibration_file_.empty()) {
      try {
        write_friction_offsets(calibration_file_, *core_, calibration_source_);
      } catch (const std::exception& ex) {
        say(log_.error, ex.what());
      }
    }
  }
  return StepStatus::kOk;
}

ControllerLoop::CommandTaken ControllerLoop::take_teleop_command(const TeleopCommand& command) {
  if (!teleop_) {
    NamedGait forward;
    forward.name = gait_name_;
    forward.lateral = core_->params().lateral.gait;
    forward.dorsal = core_->params().dorsal.gait;
    teleop_ = std::make_unique<Teleop>(teleop_params_, forward, sidewind_gait_, turn_gait_);
  }
  CommandTaken taken;
  taken.refused = teleop_->command(last_gait_time_, command);
  if (!taken.refused.empty()) {
    if (rejected_commands_++ == 0 || !started_teleop_) say(log_.warn, "cmd_vel refused: " + taken.refused);
    return taken;
  }
  if (!started_teleop_)
    say(log_.info, "cmd_vel: teleoperation drives the gait (a GaitCommand or gait parameter ends it)");
  started_teleop_ = true;
  taken.clamped = teleop_->clamped();
  if (taken.clamped) ++clamped_commands_;
  return taken;
}

void ControllerLoop::count_rejected_command(const std::string& why) {
  if (rejected_commands_++ == 0) say(log_.warn, "cmd_vel refused: " + why);
}

std::string ControllerLoop::apply_gait(std::optional<Strategy> strategy, const GaitParams& lateral,
                                       const GaitParams& dorsal) {
  // Check both planes before changing either: a refused command changes nothing.
  ControllerParams trial = core_->params();
  trial.lateral.gait = lateral;
  if (!trial.planar) trial.dorsal.gait = dorsal;
  std::string why;
  for (const auto& e : validate(trial)) why += (why.empty() ? "" : "; ") + e.parameter + ": " + e.message;
  if (!why.empty()) return why;
  core_->set_gait(Plane::kLateral, lateral);
  if (!trial.planar) core_->set_gait(Plane::kDorsal, dorsal);
  if (strategy) core_->set_strategy(*strategy);
  return {};
}

std::string ControllerLoop::apply_gait_command(std::optional<Strategy> strategy, const GaitParams& lateral,
                                               const GaitParams& dorsal) {
  if (std::string why = apply_gait(strategy, lateral, dorsal); !why.empty()) return why;
  end_teleop("a gait command");
  gait_name_.clear();
  return {};
}

std::string ControllerLoop::apply_live_parameters(const std::map<std::string, runtime::ParameterValue>& changes) {
  ControllerSettings settings;
  settings.core = core_->params();
  try {
    controller_parameter_table().apply_live(changes, settings);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (settings.gait != gait_name_ && !settings.gait.empty()) {
    const NamedGait* gait = gaits_.find(settings.gait);
    if (!gait) return "unknown gait '" + settings.gait + "' (known: " + gaits_.names() + ")";
    if (const std::string why = why_not_runnable(*gait, settings.core); !why.empty()) return why;
    settings.core = with_gait(settings.core, *gait);
  }
  // Only a changed strategy resets the windows' modes (as a GaitCommand naming one does).
  std::optional<Strategy> strategy;
  if (settings.core.strategy != core_->params().strategy) strategy = settings.core.strategy;
  if (const auto why = apply_gait(strategy, settings.core.lateral.gait, settings.core.dorsal.gait); !why.empty())
    return why;
  end_teleop("a parameter change");
  // The name stays only while the planes are the named gait's (a live amplitude makes it another).
  const NamedGait* named = settings.gait.empty() ? nullptr : gaits_.find(settings.gait);
  gait_name_ = named && runs(core_->params(), *named) ? settings.gait : "";
  return {};
}

void ControllerLoop::end_teleop(const std::string& by) {
  if (!teleop_) return;
  teleop_.reset();
  started_teleop_ = false;
  say(log_.info, by + " ends teleoperation");
}

const std::vector<std::uint8_t>& ControllerLoop::region_modes(Plane plane) {
  std::vector<std::uint8_t>& modes = plane == Plane::kLateral ? lateral_modes_ : dorsal_modes_;
  for (int r = 0; r < core_->region_count(); ++r)
    modes[static_cast<std::size_t>(r)] = static_cast<std::uint8_t>(core_->region(plane, r).mode);
  return modes;
}

void ControllerLoop::drive_teleop(double gait_time) {
  const Teleop::Output out = teleop_->update(gait_time, gait_time - last_gait_time_);
  const auto& now = core_->params();
  if (out.lateral == now.lateral.gait && (now.planar || out.dorsal == now.dorsal.gait)) return;
  if (const std::string why = apply_gait(std::nullopt, out.lateral, out.dorsal); !why.empty()) {
    say(log_.error, "teleop gait refused: " + why + "; teleoperation ends");
    teleop_.reset();
  }
}

}  // namespace snake_dc::controller
