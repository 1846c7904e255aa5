#include "snake_dc/hal/hal_component.hpp"

#include "snake_dc/hal/hal_settings.hpp"

#include <chrono>
#include <condition_variable>
#include <cstdio>

#include "sensor_msgs/msg/JointStatePubSubTypes.h"
#include "snake_dc/hal/dds_module_bus.hpp"
#include "snake_dc/hal/hebi_bus_factory.hpp"
#include "snake_dc/modules/module_messages.hpp"
#include "snake_dc/runtime/config_files.hpp"
#include "snake_dc/runtime/publisher.hpp"
#include "snake_dc/runtime/ros_names.hpp"
#include "snake_dc/runtime/steady_clock.hpp"
#include "snake_dc/runtime/subscription.hpp"
#include "snake_dc/runtime/time_conversions.hpp"
#include "snake_msgs/msg/HalDiagnosticsPubSubTypes.h"
#include "snake_msgs/msg/ImuArrayPubSubTypes.h"
#include "snake_msgs/msg/JointCommandPubSubTypes.h"

namespace snake_dc::hal {

using namespace snake_dc::runtime;

struct HalComponent::Endpoints {
  Publisher<sensor_msgs::msg::JointStatePubSubType> joint_states;
  Publisher<snake_msgs::msg::HalDiagnosticsPubSubType> diagnostics;
  Publisher<snake_msgs::msg::ImuArrayPubSubType> imu;
  sensor_msgs::msg::JointState state_msg;    // touched by the feedback thread only
  snake_msgs::msg::HalDiagnostics diag_msg;  // idem
  snake_msgs::msg::ImuArray imu_msg;         // idem
  modules::CommandFrame command_frame;       // touched by the command thread only
  std::mutex first_mutex;
  std::condition_variable first_cv;
  bool first_seen = false;
  std::vector<std::string> first_problems;
  // Last, so destroyed first: its callback writes command_frame until the reader is gone.
  std::unique_ptr<Subscription<snake_msgs::msg::JointCommandPubSubType>> commands;

  explicit Endpoints(HalComponent& c)
      : joint_states(c.participant(), topic_to_dds(c.resolve("joint_states")), QosProfile::sensor_data()),
        diagnostics(c.participant(), topic_to_dds(c.resolve("hal_diagnostics")), QosProfile::sensor_data()),
        imu(c.participant(), topic_to_dds(c.resolve("imu")), QosProfile::sensor_data()) {}
};

namespace {

/// Each module's IMU as sensor_msgs/Imu in its link's frame (module i drives link i).
void fill_imu_message(const JointStates& states, snake_msgs::msg::ImuArray& m) {
  m.header().stamp(from_ns(states.stamp_ns));
  m.imus().resize(states.imu.size());
  for (std::size_t i = 0; i < states.imu.size(); ++i) {
    const auto& r = states.imu[i];
    auto& imu = m.imus()[i];
    char frame[32];  // room for any size_t: "link_" and up to 20 digits
    std::snprintf(frame, sizeof(frame), "link_%02zu", i + 1);
    imu.header().stamp(m.header().stamp());
    imu.header().frame_id(frame);
    imu.orientation().x(r.orientation[0]);
    imu.orientation().y(r.orientation[1]);
    imu.orientation().z(r.orientation[2]);
    imu.orientation().w(r.orientation[3]);
    imu.angular_velocity().x(r.gyro[0]);
    imu.angular_velocity().y(r.gyro[1]);
    imu.angular_velocity().z(r.gyro[2]);
    imu.linear_acceleration().x(r.accelerometer[0]);
    imu.linear_acceleration().y(r.accelerometer[1]);
    imu.linear_acceleration().z(r.accelerometer[2]);
    // sensor_msgs/Imu: a covariance whose first element is -1 says the part is not provided.
    imu.orientation_covariance()[0] = states.imu_missing & modules::kFieldImuOrientation ? -1.0 : 0.0;
    imu.angular_velocity_covariance()[0] = states.imu_missing & modules::kFieldImuGyro ? -1.0 : 0.0;
    imu.linear_acceleration_covariance()[0] = states.imu_missing & modules::kFieldImuAccelerometer ? -1.0 : 0.0;
  }
}

}  // namespace

HalComponent::HalComponent(Options options, BusFactory bus_factory)
    : LifecycleNode(std::move(options), declare_hal_parameters()), bus_factory_(std::move(bus_factory)) {
  serve();
}

std::unique_ptr<ModuleBus> HalComponent::make_bus(const HalSetup& setup) {
  if (bus_factory_) return bus_factory_(*this);
  if (setup.settings.bus == ModuleBusKind::kHebi) {
    std::vector<std::uint16_t> ids;  // the group's modules in body order
    for (const auto& m : setup.calibration.modules) ids.push_back(m.id);
    return make_hebi_bus(setup.settings.hebi, std::move(ids));
  }
  return std::make_unique<DdsModuleBus>(participant(), resolve("module_feedback"), resolve("module_commands"));
}

HalComponent::~HalComponent() { stop(); }

HalCounters HalComponent::counters() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return core_ ? core_->counters() : HalCounters{};
}

std::string HalComponent::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return core_ ? core_->status() : "unconfigured";
}

void HalComponent::report_diagnostics(DiagnosticReport& report) const {
  const HalCounters c = counters();
  const std::string now = status();
  report.add("status", now);
  report.add("feedback_frames", c.feedback_frames);
  report.add("commands_received", c.commands_received);
  report.add("commands_forwarded", c.commands_forwarded);
  report.add("rejected_non_finite", c.rejected_non_finite);
  report.add("rejected_wrong_length", c.rejected_wrong_length);
  report.add("rejected_out_of_order", c.rejected_out_of_order);
  report.add("rejected_feedback", c.rejected_feedback);
  report.add("clamped_position", c.clamped_position);
  report.add("clamped_velocity", c.clamped_velocity);
  report.add("slewed", c.slewed);
  report.add("stale_holds", c.stale_holds);
  report.add("own_stalls", c.own_stalls);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (bus_)
      for (const auto& [key, value] : bus_->describe()) report.add(key, value);
  }
  if (now.rfind("fault", 0) == 0)
    report.raise(DiagnosticReport::Level::kError, now);
  else if (now.rfind("holding", 0) == 0)
    report.raise(DiagnosticReport::Level::kWarn, now);
}

CallbackReturn HalComponent::on_configure(const Parameters& p) {
  HalSetup setup;
  try {
    setup = hal_setup_from(p);
  } catch (const CalibrationError& e) {
    set_error(e.what());
    return CallbackReturn::kFailure;
  }
  RobotCalibration calibration = setup.calibration;
  const HalParams params = setup.settings.core;
  safe_mode_ = params.safe_mode;
  configure_timeout_ = setup.settings.configure_timeout;
  {
    auto endpoints = std::make_unique<Endpoints>(*this);
    auto& names = endpoints->state_msg.name();
    for (const auto& m : calibration.modules) names.push_back(m.joint_name);
    endpoints->state_msg.header().frame_id("snake_base");
    {
      std::lock_guard<std::mutex> lock(mutex_);
      core_ = std::make_unique<HalCore>(calibration, params);
      core_->reset(steady_seconds());
      endpoints_ = std::move(endpoints);
    }
    // Bus and reader outside mutex_ (see the controller's on_configure: an intra-process delivery
    // during reader creation would wait for mutex_ in our callback). The bus first: the command
    // callback writes to it.
    try {
      auto bus = make_bus(setup);
      std::lock_guard<std::mutex> lock(mutex_);  // the 1 Hz diagnostics read bus_ under it
      bus_ = std::move(bus);
    } catch (const std::exception& e) {
      set_error(e.what());
      release();
      return CallbackReturn::kFailure;
    }
    endpoints_->commands = std::make_unique<Subscription<snake_msgs::msg::JointCommandPubSubType>>(
        participant(), topic_to_dds(resolve("joint_commands")), QosProfile::sensor_data(),
        [this](const snake_msgs::msg::JointCommand& m, const auto&) {
          std::unique_lock<std::mutex> guard(mutex_);
          if (!core_ || !endpoints_) return;
          modules::CommandFrame& frame = endpoints_->command_frame;
          const auto result =
              core_->on_command(to_ns(m.header().stamp()), m.position(), m.velocity(), steady_seconds(), frame);
          guard.unlock();
          if (result == CommandResult::kForwarded) bus_->write(frame);
        });
  }
  std::string error;
  if (!bus_->open([this](const modules::FeedbackFrame& f) { handle_feedback(f); }, error)) {
    set_error("cannot open the module bus: " + error);
    release();
    return CallbackReturn::kFailure;
  }
  {
    std::unique_lock<std::mutex> lock(endpoints_->first_mutex);
    if (!endpoints_->first_cv.wait_for(lock, std::chrono::duration<double>(configure_timeout_),
                                       [&] { return endpoints_->first_seen; })) {
      lock.unlock();
      const std::string where =
          setup.settings.bus == ModuleBusKind::kHebi ? "the HEBI bus" : resolve("module_feedback");
      set_error("no module answered on " + where + " within " + std::to_string(configure_timeout_) + " s (expected " +
                std::to_string(calibration.modules.size()) + " modules)");
      release();
      return CallbackReturn::kFailure;
    }
    if (!endpoints_->first_problems.empty()) {
      std::string text = "modules do not match the calibration: ";
      for (std::size_t i = 0; i < endpoints_->first_problems.size(); ++i)
        text += (i ? "; " : "") + endpoints_->first_problems[i];
      lock.unlock();
      set_error(text);
      release();
      return CallbackReturn::kFailure;
    }
  }
  configured_ = true;
  faulted_ = false;
  watchdog_ = std::make_unique<RateLoop>(0.005, [this](double) { watchdog_tick(); });
  log_info("configured: " + std::to_string(calibration.modules.size()) + " modules answered");
  return CallbackReturn::kSuccess;
}

void HalComponent::handle_feedback(const modules::FeedbackFrame& frame) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!core_ || !endpoints_) return;
  Endpoints& e = *endpoints_;
  {
    std::lock_guard<std::mutex> first(e.first_mutex);
    if (!e.first_seen) {
      e.first_problems = core_->check_modules(frame);
      e.first_seen = true;
      e.first_cv.notify_all();
    }
  }
  if (!configured_) return;  // configure is still checking the modules
  JointStates states;
  std::string error;
  std::optional<modules::CommandFrame> safe;
  if (!core_->on_feedback(frame, steady_seconds(), states, error, safe)) {
    if (++feedback_count_ % 200 == 1) log_warn("feedback refused: " + error);
    return;
  }
  e.state_msg.header().stamp(from_ns(states.stamp_ns));
  e.state_msg.position(states.position);
  e.state_msg.velocity(states.velocity);
  e.state_msg.effort(states.effort);
  const bool send_imu = core_->imu_calibrated();
  if (send_imu) fill_imu_message(states, e.imu_msg);
  const bool send_diagnostics = ++feedback_count_ % 10 == 0;
  if (send_diagnostics) {
    const auto& c = core_->counters();
    e.diag_msg.header().stamp(from_ns(states.stamp_ns));
    e.diag_msg.status(core_->status());
    e.diag_msg.feedback_frames(c.feedback_frames);
    e.diag_msg.commands_forwarded(c.commands_forwarded);
    e.diag_msg.rejected_non_finite(c.rejected_non_finite);
    e.diag_msg.rejected_wrong_length(c.rejected_wrong_length);
    e.diag_msg.rejected_out_of_order(c.rejected_out_of_order);
    e.diag_msg.clamped_position(c.clamped_position);
    e.diag_msg.slewed(c.slewed);
    e.diag_msg.clamped_velocity(c.clamped_velocity);
    e.diag_msg.stale_holds(c.stale_holds);
    e.diag_msg.rejected_feedback(c.rejected_feedback);
    e.diag_msg.modules().resize(core_->last_feedback().size());
    for (std::size_t i = 0; i < core_->last_feedback().size(); ++i)
      modules::to_message(core_->last_feedback()[i], e.diag_msg.modules()[i]);
  }
  lock.unlock();
  if (send_imu) imu_cv_.notify_all();  // an activation may be waiting for the offsets
  // Publish outside the lock: an in-process controller answers synchronously inside publish().
  if (safe) bus_->write(*safe);
  e.joint_states.publish(e.state_msg);
  if (send_imu) e.imu.publish(e.imu_msg);
  if (send_diagnostics) e.diagnostics.publish(e.diag_msg);
}

void HalComponent::watchdog_tick() {
  if (faulted_) return;  // raised once; the worker's cleanup stops this loop
  std::string fault;
  std::optional<modules::CommandFrame> hold;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!core_) return;
    hold = core_->on_tick(steady_seconds(), fault);
  }
  if (hold) bus_->write(*hold);
  if (!fault.empty()) {
    faulted_ = true;
    raise_error("module fault: " + fault);
  }
}

CallbackReturn HalComponent::on_activate() {
  std::unique_lock<std::mutex> lock(mutex_);
  // The gyro offsets come from frames at rest before the first activation (a launcher that
  // activates right after configure gives too few): wait for them, then go on without the IMU.
  if (!imu_cv_.wait_for(lock, std::chrono::duration<double>(configure_timeout_),
                        [&] { return core_->imu_calibrated(); }))
    log_warn("gyro offsets not estimated within " + std::to_string(configure_timeout_) +
             " s of frames at rest: imu stays unpublished until the next configure");
  core_->set_active(true, steady_seconds());
  return CallbackReturn::kSuccess;
}

CallbackReturn HalComponent::on_deactivate() {
  modules::CommandFrame safe;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    core_->set_active(false);
    safe = core_->safe_frame(safe_mode_);
  }
  bus_->write(safe);
  return CallbackReturn::kSuccess;
}

void HalComponent::release() {
  watchdog_.reset();        // stops and joins (never called from the watchdog: raise_error queues)
  if (bus_) bus_->close();  // no feedback callback after this
  std::unique_ptr<Endpoints> endpoints;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    configured_ = false;
    endpoints = std::move(endpoints_);
  }
  endpoints.reset();  // outside the lock: a command callback in progress may be waiting for it
  std::lock_guard<std::mutex> lock(mutex_);
  bus_.reset();
  core_.reset();
}

CallbackReturn HalComponent::on_shutdown(State previous) {
  if (previous == State::kActive) on_deactivate();
  release();
  return CallbackReturn::kSuccess;
}

CallbackReturn HalComponent::on_error(State) {
  // Leave the modules safe once more, then drop everything: the node ends unconfigured.
  if (bus_) {
    modules::CommandFrame safe;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (core_) safe = core_->safe_frame(safe_mode_);
    }
    if (!safe.modules.empty()) bus_->write(safe);
  }
  release();
  return CallbackReturn::kSuccess;
}

}  // namespace snake_dc::hal
