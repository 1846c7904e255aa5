#include "snake_dc/controller/joint_state_step.hpp"

namespace snake_dc::controller {

JointStateStepResult step_from_joint_state(DirectionalComplianceController& core, StartupCalibration& calibration,
                                           double time, const double* positions, const double* efforts,
                                           Eigen::VectorXd& angles, Eigen::VectorXd& torques) {
  for (Eigen::Index i = 0; i < angles.size(); ++i) {
    angles[i] = positions[i];
    torques[i] = -efforts[i];  // the SEA's torque on the joint -> the environment's
  }
  JointStateStepResult result;
  result.calibration_began = calibration.begin_if_due(core, time);
  result.status = core.step(time, angles, torques);
  if (result.status == StepStatus::kOk) result.calibration_ended = calibration.end_if_due(core, time);
  return result;
}

}  // namespace snake_dc::controller
