#pragma once
/// Simulator component: the DART world standing in for the series-elastic modules.
///
/// Topics (relative names, resolved in the node's namespace, default /snake):
///   subscribes  module_commands  snake_msgs/ModuleCommandArray (best effort)
///   publishes   module_feedback  snake_msgs/ModuleFeedbackArray every control_period of sim time
///               ground_truth     snake_msgs/BodyState every ground_truth_period of sim time
///               /clock           rosgraph_msgs/Clock with every feedback (sim time, starts at 0)
///               /tf              tf2_msgs/TFMessage with every ground truth: world -> link_00..link_NN
///               robot_description std_msgs/String, the URDF (transient local, as robot_state_publisher)
///               obstacles        visualization_msgs/MarkerArray: a cylinder per peg, a box per
///                                rock, frame world (transient local; at configure and ~/reset)
///               /diagnostics     diagnostic_msgs/DiagnosticArray, 1 Hz: sim time, rejected commands
/// Parameters:
///   world_file (string, "worlds/peg_array.yaml"), robot_file (string, "robots/sea_snake.urdf")
///   mode ("lockstep" | "realtime"), physics_step (s, 0.001), control_period (s, 0.005),
///   seed (int, -1: the world file's), random_start (bool, false), start_seed (int, -1: the world
///   file's start.seed; draws a random start over the same obstacles), pose_jitter (m, 0),
///   noise_seed (int, 0: from the world seed; seeds noise and jitter),
///   angle_noise (rad, 0), torque_noise (N·m, 0), encoder_resolution (rad, 0),
///   ground_truth_period (s, 0.02), idle_feedback_rate (Hz, 50), latency_report (string, ""):
///   file to write the loop-latency statistics to on deactivate (they are also logged),
///   latency_warmup (s of sim time, 1): cycles before it are not counted,
///   module_command_lifetime (s of sim time, 0.25; 0: forever): a module with no command for
///   that long holds where it is and reports FAULT_COMMAND_EXPIRED until a command comes,
///   actuator.position_gain / actuator.velocity_gain / actuator.spring_stiffness (every module's
///   motor loop and series spring; defaults modules::SeaActuatorParams), actuator.max_velocity
///   (rad/s, 0: none; the motor's speed limit), joint.damping (N·m·s/rad, 0) / joint.friction
///   (N·m, 0) at each output joint, torque_sensing.*: resolution, offset, hysteresis (N·m, 0)
///   and thermal_drift (N·m/K, 0): the torque sensor's quantum, zero offsets, play band and
///   drift with temperature (module_sensor_model.hpp), imu.*: gyro_noise, gyro_offset,
///   gyro_thermal_drift, accel_noise, accel_offset, yaw_random_walk (each module's IMU, an
///   MPU-6000's datasheet by default: module_imu_model.hpp), contact.stiffness (N/m,
///   1e5) / contact.damping (N·s/m, 100): the 3D worlds' compliant contacts; use_sim_time (every node)
/// Lifecycle:
///   configure   builds the world (a bad world file or a start pose inside a peg is a FAILURE
///               naming the problem); the modules then answer: feedback at idle_feedback_rate
///               (wall clock), physics paused.
///   activate    physics runs. lockstep: after each feedback, wait for the module command that
///               answers it (feedback_sequence_number), apply it, advance control_period:
///               deterministic and as fast as the CPU allows. realtime: keep pace with the wall
///               clock, applying the newest command each period.
///   deactivate  physics pauses (feedback continues at the idle rate).
///   cleanup     the world is dropped.
/// Service ~/reset (snake_msgs/srv/ResetSimulation, configured states): rebuild the world with a
/// new seed, start pose or jitter without restarting the process; sim time restarts at 0.
/// NaN, infinite or out-of-range module commands are rejected per module (it keeps its last
/// valid command) and counted in the feedback's rejected_commands.
/// Threads: the loop thread (physics, feedback, ground truth; from configure to cleanup), the
/// reset worker (one ~/reset at a time; a second while one runs is refused), and the DDS
/// listener threads that deliver module commands and reset requests.

#include <array>
#include <atomic>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <thread>

#include "snake_dc/runtime/lifecycle_node.hpp"
#include "snake_dc/sim/loop_latency_meter.hpp"
#include "snake_dc/sim/simulator_setup.hpp"
#include "snake_dc/sim/snake_simulator.hpp"

namespace snake_dc::sim {

class SimulatorComponent : public runtime::LifecycleNode {
 public:
  explicit SimulatorComponent(Options options);
  ~SimulatorComponent() override;
  /// Sim time of the last published feedback, s.
  double sim_time() const { return sim_time_.load(); }
  /// Module commands rejected so far in this world (NaN/inf, unknown id, bad mode, torque limit <= 0).
  std::uint64_t rejected_commands() const;
  /// The modules' joint angles now, rad (0 for welded ones; empty when not configured).
  std::vector<double> joint_positions() const;

  /// Loop latency: from publishing a feedback to receiving the module command that answers it
  /// (simulator -> HAL -> controller -> HAL -> simulator), wall clock.
  using LatencyStats = LoopLatencyMeter::Stats;
  LatencyStats latency() const;

 protected:
  runtime::CallbackReturn on_configure(const runtime::Parameters& p) override;
  void report_diagnostics(runtime::DiagnosticReport& report) const override;
  runtime::CallbackReturn on_activate() override;
  runtime::CallbackReturn on_deactivate() override;
  void release() override;

 private:
  struct Endpoints;
  void loop();
  void publish_feedback();
  void publish_ground_truth();  // and /tf from the same poses
  /// /robot_description (the URDF) and obstacles (the field's markers), at configure and reset.
  void publish_scene();
  /// Rebuilds the world (see ~/reset); returns "" or the error.
  std::string reset(std::int64_t seed, bool random_start, double pose_jitter, std::int64_t noise_seed);
  /// "start (x, y, heading h)" of the current world.
  std::string start_text() const;

  std::unique_ptr<SnakeSimulator> simulator_;
  SimulatorSetup setup_;          // from configure: the world, physics and loop timing
  mutable std::mutex sim_mutex_;  // the loop thread vs. reset and the readers above
  std::unique_ptr<Endpoints> endpoints_;

  mutable std::mutex mutex_;
  std::condition_variable cv_;
  std::vector<modules::RawCommand> pending_;  // newest command (its valid entries)
  std::size_t module_count_ = 0;
  std::atomic<std::uint64_t> rejected_on_arrival_{0};
  std::uint64_t pending_sequence_ = 0;
  bool have_pending_ = false;
  std::atomic<bool> running_{false};
  std::atomic<bool> looping_{false};
  std::atomic<double> sim_time_{0.0};
  std::thread thread_;
  double next_ground_truth_ = 0.0;
  std::mutex reset_mutex_;    // guards the worker's start and accepting_resets_
  std::thread reset_worker_;  // builds a new world for ~/reset; joined by release()
  std::atomic<bool> resetting_{false};
  bool accepting_resets_ = false;
  LoopLatencyMeter latency_;  // guarded by mutex_
};

}  // namespace snake_dc::sim
