#include "snake_dc/hal/hal_core.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

namespace snake_dc::hal {
namespace {

std::string join(const std::vector<std::uint16_t>& ids) {
  std::string s;
  for (auto id : ids) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s;
}

}  // namespace

HalCore::HalCore(RobotCalibration calibration, HalParams params)
    : calibration_(std::move(calibration)),
      params_(params),
      gyro_offsets_(calibration_.modules.size(), params.imu_calibration_frames) {
  filters_.assign(calibration_.modules.size(), VelocityFilter(params_.velocity_cutoff_hz));
  last_setpoint_.assign(calibration_.modules.size(), 0.0);
  last_position_.assign(calibration_.modules.size(), 0.0);
}

void HalCore::reset(double now) {
  last_feedback_time_ = now;
  last_tick_time_ = now;
  last_command_time_ = now;
  newest_answered_ = true;
  have_setpoint_ = false;
  have_command_stamp_ = false;
  for (auto& f : filters_) f.reset();
  have_position_ = false;
  gyro_offsets_.reset();
  status_ = "ok";
}

std::vector<std::string> HalCore::check_modules(const modules::FeedbackFrame& frame) const {
  std::map<std::uint16_t, int> seen;
  for (const auto& m : frame.modules) ++seen[m.id];
  std::set<std::uint16_t> expected;
  for (const auto& m : calibration_.modules) expected.insert(m.id);
  std::vector<std::uint16_t> missing, extra, duplicate;
  for (auto id : expected)
    if (!seen.count(id)) missing.push_back(id);
  for (const auto& [id, count] : seen) {
    if (!expected.count(id)) extra.push_back(id);
    if (count > 1) duplicate.push_back(id);
  }
  std::vector<std::string> problems;
  if (!missing.empty()) problems.push_back("missing module ids: " + join(missing));
  if (!extra.empty()) problems.push_back("unexpected module ids: " + join(extra));
  if (!duplicate.empty()) problems.push_back("duplicate module ids: " + join(duplicate));
  return problems;
}

void HalCore::set_active(bool active, double now) {
  active_ = active;
  if (active) last_command_time_ = now;
  have_setpoint_ = false;  // the first command after activation slews from the measured angle
  have_command_stamp_ = false;
  newest_answered_ = true;
}

bool HalCore::on_feedback(const modules::FeedbackFrame& frame, double now, JointStates& states, std::string& error,
                          std::optional<modules::CommandFrame>& immediate) {
  immediate.reset();
  const auto problems = check_modules(frame);
  if (!problems.empty()) {
    error = problems.front();
    for (std::size_t i = 1; i < problems.size(); ++i) error += "; " + problems[i];
    ++counters_.rejected_feedback;
    return false;
  }
  // A non-finite reading would become a joint state or an IMU sample (and a controller input):
  // refused whole.
  auto finite = [](const auto& values) {
    for (double v : values)
      if (!std::isfinite(v)) return false;
    return true;
  };
  // Only reported fields are readings (a bus leaves the others' bits clear); the angle and a
  // torque (the module's own or the spring's) are needed.
  std::uint32_t imu_missing = 0;
  for (const auto& raw : frame.modules) {
    using namespace modules;
    auto bad = [&](std::uint32_t field, bool is_finite) { return raw.has(field) && !is_finite; };
    if (!raw.has(kFieldOutputAngle) || !(raw.has(kFieldEffort) || raw.has(kFieldSpringDeflection))) {
      error = "module id " + std::to_string(raw.id) + " reports " +
              (raw.has(kFieldOutputAngle) ? "neither its effort nor its spring deflection" : "no output angle");
      ++counters_.rejected_feedback;
      return false;
    }
    if (bad(kFieldOutputAngle, std::isfinite(raw.output_angle)) ||
        bad(kFieldSpringDeflection, std::isfinite(raw.spring_deflection)) ||
        bad(kFieldMotorAngle, std::isfinite(raw.motor_angle)) || bad(kFieldVelocity, std::isfinite(raw.velocity)) ||
        bad(kFieldTemperature, std::isfinite(raw.temperature)) || bad(kFieldEffort, std::isfinite(raw.effort)) ||
        bad(kFieldImuOrientation, finite(raw.imu.orientation)) || bad(kFieldImuGyro, finite(raw.imu.gyro)) ||
        bad(kFieldImuAccelerometer, finite(raw.imu.accelerometer))) {
      error = "non-finite feedback from module id " + std::to_string(raw.id);
      ++counters_.rejected_feedback;
      return false;
    }
    imu_missing |= ~raw.reported & (kFieldImuOrientation | kFieldImuGyro | kFieldImuAccelerometer);
  }
  const std::size_t n = calibration_.modules.size();
  last_feedback_.resize(n);
  states.position.resize(n);
  states.velocity.resize(n);
  states.effort.resize(n);
  states.imu.resize(n);
  const double dt = static_cast<double>(frame.stamp_ns - last_stamp_ns_) * 1e-9;
  for (const auto& raw : frame.modules) {
    for (std::size_t j = 0; j < n; ++j) {
      const auto& cal = calibration_.modules[j];
      if (cal.id != raw.id) continue;
      JointSample sample = joint_from_feedback(cal, raw);
      if (!raw.has(modules::kFieldVelocity))  // the angle's rate since the previous frame
        sample.velocity = have_position_ && dt > 0.0 ? (sample.position - last_position_[j]) / dt : 0.0;
      last_position_[j] = sample.position;
      states.position[j] = sample.position;
      states.velocity[j] = filters_[j].update(sample.velocity, dt);
      states.effort[j] = sample.effort;
      states.imu[j] = raw.imu;
      last_feedback_[j] = raw;
      break;
    }
  }
  // The gyro offsets from the first frames while not active (the modules hold the body still).
  if (!active_) gyro_offsets_.add_rest_frame(states.imu);
  if (gyro_offsets_.done())
    for (std::size_t j = 0; j < n; ++j) states.imu[j] = gyro_offsets_.corrected(j, states.imu[j]);
  states.imu_missing = imu_missing;
  have_position_ = true;
  states.stamp_ns = frame.stamp_ns;
  last_stamp_ns_ = frame.stamp_ns;
  last_feedback_time_ = now;
  ++counters_.feedback_frames;
  const bool repeat = have_newest_ && frame.sequence == newest_sequence_;
  if (!repeat) {
    recent_[recent_next_] = {frame.stamp_ns, frame.sequence};
    recent_next_ = (recent_next_ + 1) % recent_.size();
    recent_count_ = std::min(recent_count_ + 1, recent_.size());
    newest_sequence_ = frame.sequence;
    newest_arrival_ = now;
    newest_answered_ = false;
    have_newest_ = true;
  }
  if (!have_setpoint_) last_setpoint_ = states.position;
  if (!active_) {
    immediate = safe_frame(params_.safe_mode);
    newest_answered_ = true;
  } else if (repeat && newest_answered_ && last_answer_ && last_answer_->feedback_sequence == frame.sequence) {
    immediate = last_answer_;
  }
  return true;  // status: only a fresh command ends "holding" (on_command)
}

std::uint64_t HalCore::sequence_for(std::int64_t stamp_ns) const {
  for (std::size_t i = 0; i < recent_count_; ++i)
    if (recent_[i].first == stamp_ns) return recent_[i].second;
  return newest_sequence_;
}

bool HalCore::stamp_seen(std::int64_t stamp_ns) const {
  for (std::size_t i = 0; i < recent_count_; ++i)
    if (recent_[i].first == stamp_ns) return true;
  return false;
}

CommandResult HalCore::on_command(std::int64_t stamp_ns, const std::vector<double>& position,
                                  const std::vector<double>& velocity, double now, modules::CommandFrame& out) {
  const std::size_t n = calibration_.modules.size();
  ++counters_.commands_received;
  if (position.size() != n || (!velocity.empty() && velocity.size() != n)) {
    ++counters_.rejected_wrong_length;
    return CommandResult::kRejectedWrongLength;
  }
  for (std::size_t j = 0; j < n; ++j) {
    if (!std::isfinite(position[j]) || (!velocity.empty() && !std::isfinite(velocity[j]))) {
      ++counters_.rejected_non_finite;
      return CommandResult::kRejectedNonFinite;
    }
  }
  if (!active_) return CommandResult::kNotActive;
  // Older than the last forwarded command while module time has reached that one: a stale
  // command after a fresher one. (Module time behind it means the modules' clock restarted.)
  if (have_command_stamp_ && stamp_ns < last_command_stamp_ns_ && last_stamp_ns_ >= last_command_stamp_ns_) {
    ++counters_.rejected_out_of_order;
    return CommandResult::kRejectedOutOfOrder;
  }
  // Module time since the previous command. A stamp that does not advance but answers a feedback
  // we saw (a repeated answer; a paused simulator's frames) means no module time passed: the set
  // point stays, however long the wall clock took. A stamp we never saw (a command without one) slews by the
  // wall time since the previous command.
  double dt = 0.0;
  if (have_setpoint_) {
    if (stamp_ns > last_command_stamp_ns_)
      dt = static_cast<double>(stamp_ns - last_command_stamp_ns_) * 1e-9;
    else if (!stamp_seen(stamp_ns))
      dt = std::max(0.0, now - last_command_time_);
  }
  out.feedback_sequence = sequence_for(stamp_ns);
  out.stamp_ns = stamp_ns;
  out.modules.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    std::uint32_t limits = 0;
    double applied = 0.0;
    // Slew from the last set point; before the first command, from the measured angle.
    out.modules[j] = limited_command(calibration_.modules[j], position[j], velocity.empty() ? 0.0 : velocity[j],
                                     last_setpoint_[j], have_setpoint_ ? dt : -1.0, limits, applied);
    if (limits & kLimitPosition) ++counters_.clamped_position;
    if (limits & kLimitSlew) ++counters_.slewed;
    if (limits & kLimitVelocity) ++counters_.clamped_velocity;
    last_setpoint_[j] = applied;
  }
  have_setpoint_ = true;
  last_command_time_ = now;
  last_command_stamp_ns_ = stamp_ns;
  have_command_stamp_ = true;
  if (out.feedback_sequence == newest_sequence_) newest_answered_ = true;
  last_answer_ = out;
  ++counters_.commands_forwarded;
  status_ = "ok";
  return CommandResult::kForwarded;
}

std::optional<modules::CommandFrame> HalCore::on_tick(double now, std::string& fault) {
  fault.clear();
  // A tick later than a module timeout after the previous one: the HAL itself was stalled
  // (SIGSTOP, a swapped-out machine), and the feedback that came meanwhile waits in the bus
  // queue. The modules get a fresh module timeout from now before they are judged.
  if (now - last_tick_time_ > params_.module_timeout) {
    last_feedback_time_ = std::max(last_feedback_time_, now);
    ++counters_.own_stalls;
  }
  last_tick_time_ = now;
  if (now - last_feedback_time_ > params_.module_timeout) {
    fault = "no module feedback for " + std::to_string(now - last_feedback_time_) + " s (timeout " +
            std::to_string(params_.module_timeout) + " s)";
    status_ = "fault: " + fault;
    return std::nullopt;
  }
  const bool stale =
      now - newest_arrival_ > params_.command_lifetime || now - last_command_time_ > params_.command_lifetime;
  if (active_ && !newest_answered_ && stale) {
    newest_answered_ = true;
    ++counters_.stale_holds;
    status_ = "holding: stale commands";
    have_setpoint_ = false;  // resume by slewing from where the modules hold
    last_answer_ = safe_frame(modules::ModuleMode::kHold);
    return last_answer_;
  }
  return std::nullopt;
}

modules::CommandFrame HalCore::safe_frame(modules::ModuleMode mode) const {
  modules::CommandFrame frame;
  frame.feedback_sequence = newest_sequence_;
  frame.stamp_ns = last_stamp_ns_;
  for (std::size_t j = 0; j < calibration_.modules.size(); ++j) {
    const auto& cal = calibration_.modules[j];
    modules::RawCommand c;
    c.id = cal.id;
    c.mode = mode;
    c.position = j < last_feedback_.size() ? last_feedback_[j].output_angle : cal.zero_offset;
    c.torque_limit = cal.torque_limit;
    frame.modules.push_back(c);
  }
  return frame;
}

}  // namespace snake_dc::hal
