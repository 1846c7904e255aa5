#pragma once
/// Controller component: the directional-compliance control core on the robot's topics.
///
/// Topics (relative names, resolved in the node's namespace, default /snake):
///   subscribes  joint_states      sensor_msgs/JointState (effort = SEA torque, N·m)
///               gait              snake_msgs/GaitCommand (reliable, transient local)
///               cmd_vel           geometry_msgs/Twist (best effort: any writer matches): teleop
///                                 (controller/teleop.hpp; docs/gaits.md), from the first one taken;
///                                 beyond teleop.max_* clamped (counted, warned once a second), NaN refused
///               joy               sensor_msgs/Joy: the same through joy_file's mapping while
///                                 its enable button is held
///               goal_pose         geometry_msgs/PoseStamped in odom (RViz's "2D Goal Pose", best
///                                 effort): a Traverse goal to it, preempting the running one, as
///                                 nav2 does; other frames and non-finite ones refused and counted
///   publishes   joint_commands    snake_msgs/JointCommand, stamped with the joint state it answers
///               controller_state  snake_msgs/ControllerState, every step
///               /diagnostics      diagnostic_msgs/DiagnosticArray, 1 Hz: rejected joint states and
///                                 cmd_vel, clamped cmd_vel, strategy, gait, teleop, odometry; WARN while holding
///   and, from configure to cleanup, the odometry (odometry_publisher.hpp): robot_description,
///   joint_states, imu and (optional) external_pose in; odom (nav_msgs/Odometry) and /tf
///   odom -> base_link out
/// Action (from configure to cleanup; goals accepted while active): traverse
///   (snake_msgs/action/Traverse, traverse_server.hpp): crawl to a point of the odom frame, steering
///   the running gait through the teleop on the odometry heading; cmd_vel is refused meanwhile.
/// The controller steps once per joint state (the HAL publishes one per module feedback), with
/// the state's stamp as time, so a lockstep run is deterministic. External torque = -effort.
/// The step itself is ControllerLoop's (controller_loop.hpp: the same one snake_experiment's
/// in-process trial runs); this class is its DDS side.
/// Parameters: every field of controller::ControllerParams under the same dotted names
///   (--print-parameters gives types, defaults and ranges):
///   strategy, planar, module_count, window_slope, window_margin, centralised, control_period,
///   absition_frame, region_count, absition_source, exit_rule, transition_rate (rad/s, 2.2089:
///   the set points' speed while a gait change blends in);
///   lateral.* and dorsal.* (one set per plane): amplitude, spatial_frequency, temporal_frequency,
///   offset, phase, mass, damping, stiffness, amplitude_min, amplitude_max, threshold_lower,
///   threshold_upper, threshold_scale, torque_deadband, zero_amplitude_threshold; and
///   friction_calibration ("none" | "startup" | "file"), calibration_cycles (gait cycles, 3),
///   calibration_file (YAML with lateral/dorsal offsets and optional per-region lists
///   lateral_regions/dorsal_regions: read for "file", written after "startup" when set),
///   state_timeout (s, 0.1, wall clock), max_stamp_step (s, 1: a joint state stamped earlier than
///   the last step or further ahead is refused and counted; any jump is taken after activation
///   or a hold); odometry_period (s of stamp time, 0.02), odometry.friction_law (per_axis),
///   odometry.friction_ratio (3),
///   odometry.contact_height (m, 0.005): the ground the odometry assumes (body_odometry.hpp);
///   odometry.model, odometry.held_load, odometry.held_contrast, odometry.held_weight (the
///   held-link models), odometry.contact_gate (m, 0.05: contact_track),
///   odometry.filter.along_error, odometry.filter.across_error,
///   odometry.filter.error_walk, odometry.filter.step_noise, odometry.filter.position_floor (the
///   pose filter whose covariance odom carries: pose_filter.hpp), units and defaults in
///   controller_settings.cpp's table; gait (a gait of gait_file
///   by name, "": the plane parameters as given), gait_file ("gaits/sea_snake.yaml"); cmd_vel_timeout (s of gait time,
///   0.5: the deadman), teleop.max_linear (m/s), teleop.max_angular (rad/s), teleop.max_offset (rad), teleop.ramp_time
///   (s), teleop.sidewind_gait, teleop.turn_gait, joy_file
///   ("teleop/joy_logitech_dual_action.yaml"); traverse.heading_band (rad), traverse.speed,
///   traverse.jam_window (s), traverse.jam_distance (m), traverse.jam_abort (s),
///   traverse.progress_window (s), traverse.progress_distance (m), traverse.goal_pose_tolerance (m),
///   traverse.arrival_radius (m), traverse.arrival_overshoot (m),
///   traverse.feedback_period (s): the Traverse action (traverse_goal.hpp); use_sim_time (every node).
///   Live (set_parameters while inactive or active, applied at once as a GaitCommand would be):
///   strategy, gait and each plane's amplitude, spatial_frequency, temporal_frequency, offset, phase
///   (each ends teleop, as a GaitCommand does);
///   the others are read at configure (parameter_services.hpp).
/// Lifecycle:
///   configure   validate parameters (each violation names its parameter and range: FAILURE,
///               stays unconfigured), build the core, create the endpoints.
///   activate    command output on; the gait resumes from the current shape and phase; the
///               first activation runs the friction calibration when asked.
///   active      malformed joint states (wrong length, NaN, inf) are dropped and counted; no
///               joint state for state_timeout -> holding is reported (the HAL holds the
///               modules), and the controller resumes when states return. cmd_vel is taken only
///               here; refused ones (NaN, beyond limits, no gait for the motion) are counted.
///   deactivate  command output off: the HAL answers with its safe mode, the snake stops; a
///               running Traverse goal ends ABORTED (outcome STOPPED).
/// Threads: the DDS listener thread steps the core on each joint state (under the component's
/// mutex, publishing outside it); the watchdog (a RateLoop, every 10 ms of wall time) reports
/// holding when joint states stop; the lifecycle worker runs the transitions.

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "snake_dc/controller/controller_loop.hpp"
#include "snake_dc/controller/controller_settings.hpp"
#include "snake_dc/controller/controller_setup.hpp"
#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/controller/gait_library_file.hpp"
#include "snake_dc/controller/joy_mapping_file.hpp"
#include "snake_dc/controller/odometry_publisher.hpp"
#include "snake_dc/controller/traverse_server.hpp"
#include "snake_dc/runtime/lifecycle_node.hpp"

namespace sensor_msgs::msg {
class JointState;
}  // namespace sensor_msgs::msg
namespace snake_msgs::msg {
class GaitCommand;
}  // namespace snake_msgs::msg
namespace geometry_msgs::msg {
class PoseStamped;
}  // namespace geometry_msgs::msg

namespace snake_dc::controller {

class ControllerComponent : public runtime::LifecycleNode {
 public:
  explicit ControllerComponent(Options options);
  ~ControllerComponent() override;

  std::uint32_t rejected_joint_states() const { return rejected_.load(); }
  bool holding() const { return holding_.load(); }
  /// Joint states that arrived while not active (not stepped, not answered).
  std::uint64_t ignored_joint_states() const { return ignored_.load(); }
  /// cmd_vel messages refused (non-finite, a motion without a gait, a goal running), since configure.
  std::uint32_t rejected_cmd_vel() const;
  /// goal_pose messages refused (another frame, not finite, or a goal that cannot start now).
  std::uint32_t rejected_goal_poses() const { return rejected_goal_poses_.load(); }
  /// cmd_vel (and joystick) commands taken clamped to teleop.max_linear / max_angular.
  std::uint32_t clamped_cmd_vel() const;

 protected:
  runtime::CallbackReturn on_configure(const runtime::Parameters& p) override;
  runtime::CallbackReturn on_activate() override;
  runtime::CallbackReturn on_deactivate() override;
  void release() override;
  std::string on_live_parameters(const std::map<std::string, runtime::ParameterValue>& changes) override;
  void report_diagnostics(runtime::DiagnosticReport& report) const override;

 private:
  struct Endpoints;
  /// The loop, per joint state: ControllerLoop's stamp check and update (with the Traverse
  /// goal's command), then the outputs published (controller_state_message.cpp fills them).
  void on_joint_state(const sensor_msgs::msg::JointState& js);
  /// The step's joint_commands and controller_state messages. Holds mutex_.
  void fill_outputs(const sensor_msgs::msg::JointState& js, double gait_time);
  void watchdog_tick();
  /// A GaitCommand: checked whole, then applied (teleop ends), or refused and logged.
  void on_gait_command(const snake_msgs::msg::GaitCommand& g);
  /// A cmd_vel (or a joystick's): handed to the loop, or refused and counted while a Traverse
  /// goal drives the teleop.
  void on_teleop_command(const controller::TeleopCommand& command);
  /// A goal_pose (RViz's "2D Goal Pose"): a Traverse goal to its position, preempting the running
  /// one, as nav2 takes it; other frames and non-finite positions refused and counted.
  void on_goal_pose(const geometry_msgs::msg::PoseStamped& m);
  /// Why a Traverse goal cannot start now ("" when it can).
  std::string why_traverse_cannot_start() const;

  mutable std::mutex mutex_;
  std::unique_ptr<ControllerLoop> loop_;  // configure to cleanup: the per-step logic
  std::unique_ptr<Endpoints> endpoints_;
  std::unique_ptr<OdometryPublisher> odometry_;  // configure to cleanup, its own threads and mutex
  std::unique_ptr<TraverseServer> traverse_;     // configure to cleanup, its own mutex (after mutex_)
  std::atomic<bool> holding_{false};
  std::atomic<std::uint32_t> rejected_{0};
  std::atomic<std::uint64_t> ignored_{0};
  std::unique_ptr<runtime::RateLoop> watchdog_;  // state timeout, every 10 ms of wall time
  std::atomic<double> last_state_wall_{0.0};
  double state_timeout_ = 0.0;  // s, from state_timeout at configure
  controller::JoyMapping joy_mapping_;
  controller::TeleopParams teleop_limits_;  // the joystick's axes scale to these; clamps warn of them
  double last_clamp_warning_ = -1e300;      // s, steady clock: clamps are warned about at most once a second
  std::atomic<std::uint32_t> rejected_goal_poses_{0};
  double goal_pose_tolerance_ = 0.0;  // m, from traverse.goal_pose_tolerance at configure
};

}  // namespace snake_dc::controller
