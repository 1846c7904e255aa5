#pragma once
/// The controller's settings and the one table that declares them as ROS 2 parameters.

#include <string>

#include "snake_dc/controller/body_odometry.hpp"
#include "snake_dc/controller/controller_params.hpp"
#include "snake_dc/controller/teleop.hpp"
#include "snake_dc/controller/traverse_goal.hpp"
#include "snake_dc/runtime/parameter_table.hpp"

namespace snake_dc::controller {

/// Everything the controller's parameters set: the core's parameters and the component's own.
struct ControllerSettings {
  controller::ControllerParams core;
  std::string friction_calibration = "startup";    ///< none | startup | file
  double calibration_cycles = 3.0;                 ///< gait cycles measured at startup
  std::string calibration_file;                    ///< friction offsets YAML: read for "file", written after "startup"
  double state_timeout = 0.1;                      ///< no joint state this long -> holding, s (wall clock)
  double max_stamp_step = 1.0;                     ///< largest forward jump of joint-state stamps taken, s
  double odometry_period = 0.02;                   ///< odom and odom -> base_link every this, s of stamp time
  controller::OdometryParams odometry;             ///< the ground the odometry assumes
  std::string gait;                                ///< a gait of gait_file by name ("": the plane parameters as given)
  std::string gait_file = "gaits/sea_snake.yaml";  ///< the gait library
  controller::TeleopParams teleop;                 ///< cmd_vel limits, deadman and ramps
  std::string sidewind_gait = "sidewinding";       ///< what linear.y runs
  std::string turn_gait = "differential_turning";  ///< what angular.z runs at linear.x = 0
  std::string joy_file = "teleop/joy_logitech_dual_action.yaml";  ///< joystick axes -> cmd_vel
  controller::TraverseParams traverse;    ///< the Traverse action's heading control and jam rule
  double traverse_feedback_period = 0.1;  ///< s of stamp time between Traverse feedback messages
};

/// The parameters' defaults: the core's, with the dorsal plane still (the paper's rock pile: A0 = 0).
ControllerSettings controller_defaults();

/// Name, member, description (units), range and liveness of every controller parameter.
const runtime::ParameterTable<ControllerSettings>& controller_parameter_table();

/// The controller's parameter declarations (the table's, with controller_defaults()).
runtime::ParameterDeclarations declare_controller_parameters();
/// Settings from loaded parameters (controller::validate() still applies to the core's).
ControllerSettings controller_settings_from(const runtime::Parameters& p);
/// The core's part of controller_settings_from().
controller::ControllerParams controller_params_from(const runtime::Parameters& p);

}  // namespace snake_dc::controller
