#pragma once
/// HAL component: the series-elastic modules as joints, the same for simulated or real modules.
///
/// Topics (relative names, resolved in the node's namespace, default /snake):
///   subscribes  joint_commands   snake_msgs/JointCommand   (best effort, keep last 1)
///               module_feedback  snake_msgs/ModuleFeedbackArray (bus dds; bus hebi: HEBI's group)
///   publishes   joint_states     sensor_msgs/JointState: position rad, velocity rad/s (filtered),
///                                effort = SEA spring torque N·m; stamp = the feedback's stamp
///               module_commands  snake_msgs/ModuleCommandArray (bus dds)
///               imu              snake_msgs/ImuArray: each module's sensor_msgs/Imu (frame link_NN,
///                                gyro offsets removed), every feedback once the offsets are estimated
///               hal_diagnostics  snake_msgs/HalDiagnostics at 1/10 of the feedback rate
///               /diagnostics     diagnostic_msgs/DiagnosticArray, 1 Hz: status and every counter;
///                                ERROR on a fault, WARN while holding
/// Parameters:
///   calibration_file (string, ""): module calibration YAML; "" = default SEA snake of module_count
///   module_count (int, 16), module_timeout (s, 0.25), command_lifetime (s, 0.1),
///   configure_timeout (s, 2.0), safe_mode ("hold" | "limp"), velocity_cutoff (Hz, 20),
///   imu_calibration_frames (50): frames at rest before activation that estimate the gyro offsets;
///   bus ("dds" | "hebi"): the module bus; hebi.imitation (false), hebi.family ("*"), hebi.names
///   (head to tail), hebi.lookup_timeout (s, 5), hebi.feedback_frequency (Hz, 200),
///   hebi.command_lifetime (s, 0.25): HEBI's group (docs/hardware.md);
///   use_sim_time (every node)
/// Lifecycle (as ros2_control hardware interfaces):
///   configure   load calibration, open the bus, wait for feedback: exactly the calibrated ids
///               must answer (missing, unexpected or duplicate ids -> FAILURE naming them).
///   inactive    joint states are published; every feedback is answered with safe_mode.
///   activate    first waits (up to configure_timeout) for the gyro offsets' frames at rest,
///               then joint commands are limited (position clamp, velocity slew) and forwarded;
///               NaN, infinite or wrong-length commands are refused whole and counted.
///   active      a feedback with no command within command_lifetime is answered with hold;
///               fresh commands resume (slewed from the held angle).
///   deactivate  back to inactive: modules get safe_mode.
///   fault       no feedback for module_timeout -> error processing: commands stop, the modules
///               get safe_mode once more, the node ends unconfigured with the fault in last_error.
/// Threads: the bus's receive thread (DDS's listener, or HEBI's feedback thread) turns each feedback
/// into joint states and answers it; the
/// DDS listener thread takes joint commands; the watchdog (a RateLoop, every 5 ms of wall time)
/// enforces command_lifetime and module_timeout; the lifecycle worker runs the transitions.

#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "snake_dc/hal/hal_core.hpp"
#include "snake_dc/hal/hal_settings.hpp"
#include "snake_dc/hal/hal_setup.hpp"
#include "snake_dc/hal/module_bus.hpp"
#include "snake_dc/runtime/lifecycle_node.hpp"

namespace snake_dc::hal {

class HalComponent : public runtime::LifecycleNode {
 public:
  /// Builds a bus for the configured node (default: the `bus` parameter's); tests pass a test double.
  using BusFactory = std::function<std::unique_ptr<ModuleBus>(HalComponent&)>;

  explicit HalComponent(Options options, BusFactory bus_factory = {});
  ~HalComponent() override;
  /// Counters and status (thread safe copy).
  HalCounters counters() const;
  std::string status() const;

 protected:
  runtime::CallbackReturn on_configure(const runtime::Parameters& p) override;
  void report_diagnostics(runtime::DiagnosticReport& report) const override;
  runtime::CallbackReturn on_activate() override;
  runtime::CallbackReturn on_deactivate() override;
  runtime::CallbackReturn on_shutdown(runtime::State previous) override;
  runtime::CallbackReturn on_error(runtime::State previous) override;
  void release() override;

 private:
  struct Endpoints;
  std::unique_ptr<ModuleBus> make_bus(const HalSetup& setup);
  void handle_feedback(const modules::FeedbackFrame& frame);
  void watchdog_tick();
  void write_outside_lock(std::optional<modules::CommandFrame> frame);

  BusFactory bus_factory_;
  mutable std::mutex mutex_;
  std::condition_variable imu_cv_;  // with mutex_: the gyro offsets are estimated
  std::unique_ptr<HalCore> core_;
  std::unique_ptr<ModuleBus> bus_;
  std::unique_ptr<Endpoints> endpoints_;
  modules::ModuleMode safe_mode_ = modules::ModuleMode::kHold;
  double configure_timeout_ = 2.0;
  std::atomic<bool> configured_{false};
  std::unique_ptr<runtime::RateLoop> watchdog_;
  std::atomic<bool> faulted_{false};  // lifetimes and module timeout, every 5 ms of wall time
  std::uint64_t feedback_count_ = 0;
};

}  // namespace snake_dc::hal
