#pragma once
/// One controller step from a joint state, written once for the controller component (each
/// sensor_msgs/JointState) and the in-process trials (each HAL joint state): the environment's
/// torque on a joint is minus the series-elastic actuator's (the effort), and the startup friction
/// calibration begins before the step that reaches its start and ends after the step that reaches
/// its end.

#include <Eigen/Core>

#include "snake_dc/controller/directional_compliance_controller.hpp"
#include "snake_dc/controller/friction_calibration.hpp"

namespace snake_dc::controller {

struct JointStateStepResult {
  StepStatus status = StepStatus::kOk;
  bool calibration_began = false;  ///< this step started the friction calibration
  bool calibration_ended = false;  ///< this step finished it: the offsets are set
};

/// Steps `core` at gait time `time` (s) with `positions` (rad) and `efforts` (N·m), module_count
/// values each; `angles` and `torques` (module_count) hold the step's inputs, so no step allocates.
JointStateStepResult step_from_joint_state(DirectionalComplianceController& core, StartupCalibration& calibration,
                                           double time, const double* positions, const double* efforts,
                                           Eigen::VectorXd& angles, Eigen::VectorXd& torques);

}  // namespace snake_dc::controller
