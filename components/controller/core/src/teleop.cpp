#include "snake_dc/controller/teleop.hpp"

#include <algorithm>
#include <cmath>

namespace snake_dc::controller {

namespace {

double approach(double value, double target, double step) { return value + std::clamp(target - value, -step, step); }

}  // namespace

std::optional<TeleopCommand> joy_command(const JoyMapping& mapping, const TeleopParams& limits, const float* axes,
                                         std::size_t axis_count, const std::int32_t* buttons,
                                         std::size_t button_count) {
  const auto held = mapping.enable_button >= 0 && static_cast<std::size_t>(mapping.enable_button) < button_count &&
                    buttons[mapping.enable_button] != 0;
  if (!held) return std::nullopt;
  auto axis = [&](int index, double scale, double limit) {
    if (index < 0 || static_cast<std::size_t>(index) >= axis_count) return 0.0;
    const double a = static_cast<double>(axes[index]);
    return std::isfinite(a) ? std::clamp(a * scale, -1.0, 1.0) * limit : a;  // a NaN stays NaN: refused
  };
  return TeleopCommand{axis(mapping.axis_linear_x, mapping.scale_linear_x, limits.max_linear),
                       axis(mapping.axis_linear_y, mapping.scale_linear_y, limits.max_linear),
                       axis(mapping.axis_angular_z, mapping.scale_angular_z, limits.max_angular)};
}

const char* to_string(TeleopMotion motion) {
  switch (motion) {
    case TeleopMotion::kStopped:
      return "stopped";
    case TeleopMotion::kForward:
      return "forward";
    case TeleopMotion::kSidewind:
      return "sidewind";
    case TeleopMotion::kTurnInPlace:
      return "turn_in_place";
  }
  return "?";
}

Teleop::Teleop(const TeleopParams& params, NamedGait forward, std::optional<NamedGait> sidewind,
               std::optional<NamedGait> turn)
    : params_(params), forward_(std::move(forward)), sidewind_(std::move(sidewind)), turn_(std::move(turn)) {}

std::string Teleop::command(double time, const TeleopCommand& asked) {
  if (!std::isfinite(asked.linear_x) || !std::isfinite(asked.linear_y) || !std::isfinite(asked.angular_z))
    return "a non-finite velocity";
  const TeleopCommand c{std::clamp(asked.linear_x, -params_.max_linear, params_.max_linear),
                        std::clamp(asked.linear_y, -params_.max_linear, params_.max_linear),
                        std::clamp(asked.angular_z, -params_.max_angular, params_.max_angular)};
  const bool clamped = c.linear_x != asked.linear_x || c.linear_y != asked.linear_y || c.angular_z != asked.angular_z;
  TeleopMotion wanted = TeleopMotion::kStopped;
  if (c.linear_y != 0.0 && std::abs(c.linear_y) >= std::abs(c.linear_x))
    wanted = TeleopMotion::kSidewind;
  else if (c.linear_x != 0.0)
    wanted = TeleopMotion::kForward;
  else if (c.angular_z != 0.0)
    wanted = TeleopMotion::kTurnInPlace;
  if (wanted == TeleopMotion::kSidewind && !sidewind_)
    return "sidewinding needs the dorsal plane (planar: false) and a sidewinding gait";
  if (wanted == TeleopMotion::kTurnInPlace && !turn_)
    return "turning in place needs the dorsal plane (planar: false) and a turn-in-place gait";
  target_ = c;
  wanted_ = wanted;
  last_command_ = time;
  clamped_ = clamped;
  return {};
}

const NamedGait& Teleop::gait_of(TeleopMotion m) const {
  if (m == TeleopMotion::kSidewind) return *sidewind_;
  if (m == TeleopMotion::kTurnInPlace) return *turn_;
  return forward_;
}

Teleop::Output Teleop::update(double time, double dt) {
  const bool expired = timed_out(time);
  const TeleopMotion wanted = expired ? TeleopMotion::kStopped : wanted_;
  const double step = std::max(0.0, dt) / params_.ramp_time;
  // A different motion: ramp the current one to a straight standstill, then start the new one.
  const bool at_rest = engage_ == 0.0 && speed_ == 0.0 && offset_ == 0.0;
  if (wanted != motion_ && wanted != TeleopMotion::kStopped && at_rest) motion_ = wanted;
  double speed_target = 0.0, offset_target = 0.0;
  const bool running = wanted == motion_ && wanted != TeleopMotion::kStopped;
  if (running) {
    if (motion_ == TeleopMotion::kForward) {
      speed_target = target_.linear_x / params_.max_linear;
      // A positive lateral offset turns a forward crawl clockwise (tests/experiment/test_gait_signatures).
      offset_target =
          -params_.max_offset * target_.angular_z / params_.max_angular * (target_.linear_x < 0 ? -1.0 : 1.0);
    } else if (motion_ == TeleopMotion::kSidewind) {
      speed_target = target_.linear_y / params_.max_linear;
    } else {
      speed_target = target_.angular_z / params_.max_angular;
    }
  }
  speed_ = approach(speed_, speed_target, step);
  engage_ = approach(engage_, running ? 1.0 : 0.0, step);
  offset_ = approach(offset_, offset_target, step * params_.max_offset);
  if (!running && engage_ == 0.0 && speed_ == 0.0 && offset_ == 0.0 && wanted == TeleopMotion::kStopped)
    motion_ = TeleopMotion::kStopped;

  const NamedGait& g = gait_of(motion_);
  Output out;
  out.motion = motion_;
  out.lateral = g.lateral;
  out.dorsal = g.dorsal;
  for (GaitParams* p : {&out.lateral, &out.dorsal}) {
    p->amplitude *= engage_;
    p->temporal_frequency *= speed_;
  }
  out.lateral.offset += offset_;
  return out;
}

}  // namespace snake_dc::controller
