#pragma once
/// The paper's controller: serpenoid gait + travelling activation windows + shape-based compliance
/// on each window's amplitude + absition + directional compliance switched by a dynamical system.
///
/// Pure and deterministic: plain numbers in, joint set points out. No DDS, YAML, clocks or heap
/// allocation in step(); all storage is sized by the constructor.

#include <Eigen/Core>
#include <array>
#include <vector>

#include "snake_dc/controller/activation_windows.hpp"
#include "snake_dc/controller/body_regions.hpp"
#include "snake_dc/controller/controller_params.hpp"
#include "snake_dc/controller/friction_calibration.hpp"

namespace snake_dc::controller {

/// Why step() did or did not advance the controller.
enum class StepStatus {
  kOk,                 ///< integrated; set points updated
  kRejectedSize,       ///< joint_angles or external_torque not of size module_count
  kRejectedNonFinite,  ///< a NaN or infinite angle or torque
  kRejectedTime,       ///< time not finite, or earlier than the previous step
};

class DirectionalComplianceController {
 public:
  /// Throws std::invalid_argument listing every violation when validate(params) is not empty.
  explicit DirectionalComplianceController(const ControllerParams& params);

  /// Advances to `time` (s): joint angles (rad) and external torques (N·m, the environment's torque
  /// on each joint, positive toward positive angle) per module, head to tail. A rejected input
  /// changes nothing: set points and window state stay as they were.
  StepStatus step(double time, const Eigen::Ref<const Eigen::VectorXd>& joint_angles,
                  const Eigen::Ref<const Eigen::VectorXd>& external_torque);

  /// Joint set points after the last accepted step, rad, head to tail.
  const Eigen::VectorXd& setpoints() const { return setpoints_; }
  /// The windows of a plane, head to tail (empty for the dorsal plane in planar mode).
  const ActivationWindows& windows(Plane plane) const { return planes_[index(plane)].windows; }
  /// The body regions of a plane, head to tail (region_count() of them; kept in both frames, used
  /// for the modes only in the "region" frame).
  const BodyRegion& region(Plane plane, int r) const {
    return planes_[index(plane)].regions[static_cast<std::size_t>(r)];
  }
  int region_count() const { return params_.region_count; }
  /// External torques after the deadband, as used by the admittance, N·m.
  const Eigen::VectorXd& used_torque() const { return used_torque_; }
  /// Largest |previous set point - measured angle| seen in the last step, rad.
  double max_tracking_error() const { return max_tracking_error_; }
  /// Time of the last accepted step, s (0 before the first).
  double time() const { return last_time_; }
  const ControllerParams& params() const { return params_; }

  /// Switches strategy; windows keep their amplitudes, modes restart from NC under "ds".
  void set_strategy(Strategy strategy);
  /// Changes a plane's gait; returns the violations and changes nothing if there are any.
  /// A0 and omega apply at once (phase-continuous); a new eta or phi re-creates the windows (their
  /// compliance state restarts: the windows of one wave do not map onto another's). The set
  /// points then move to the new gait's at most transition_rate per second each, until they
  /// have caught up with it (in_transition()).
  std::vector<ParameterError> set_gait(Plane plane, const GaitParams& gait);
  /// Whether set points are still being brought to the gait set by set_gait().
  bool in_transition() const { return transitioning_; }

  /// Starts collecting the friction offset (windows run the strategy's resting mode, initial_mode():
  /// NC for nc and ds, PDC for pdc and ds_pdc; absitions stay zero).
  void begin_friction_calibration();
  /// Ends collection: the mean deviation of each plane becomes its friction offset, absitions
  /// restart from zero. Returns false (offsets unchanged) if nothing was collected.
  bool end_friction_calibration();
  bool calibrating() const { return calibrating_; }
  /// Friction offset c_p subtracted in the window absition integral, rad.
  double friction_offset(Plane plane) const { return planes_[index(plane)].friction_offset; }
  /// Sets the plane's offset and, as a default, every region's.
  void set_friction_offset(Plane plane, double offset);
  /// Friction offset of one region (region frame), rad.
  void set_region_friction_offset(Plane plane, int r, double offset) {
    planes_[index(plane)].regions[static_cast<std::size_t>(r)].friction_offset = offset;
  }

  /// Back to the state right after construction (keeps friction offsets and strategy).
  void reset();

 private:
  struct PlaneData {
    bool enabled = false;
    std::vector<Eigen::Index> joints;  // module indices of this plane
    std::vector<double> s;             // body positions of those joints
    std::vector<double> sin_psi;       // sin(psi), last step
    std::vector<double> sin_spatial;   // sin(eta s + phi): sin(psi) = this cos(tau) - cos(..) sin(tau)
    std::vector<double> cos_spatial;
    std::vector<double> sigmoid_factor;  // exp(-m s), see ActivationWindows::weights_batch
    std::vector<double> weights;         // joints x kMaxWindowsPerPlane, row-major
    ActivationWindows windows;
    double temporal_phase = 0.0;
    double friction_offset = 0.0;
    FrictionCalibration calibration;
    std::vector<int> joint_region;                     // region of each joint of this plane
    std::array<int, kMaxBodyRegions> region_joints{};  // joints per region
    std::array<BodyRegion, kMaxBodyRegions> regions{};
  };
  static int index(Plane plane) { return static_cast<int>(plane); }
  void configure_plane(Plane plane);
  void update_spatial_terms(Plane plane);
  void step_plane(Plane plane, double dt, double dt_integrate, const Eigen::Ref<const Eigen::VectorXd>* angles);

  ControllerParams params_;
  PlaneData planes_[kPlaneCount];
  Eigen::VectorXd setpoints_;
  Eigen::VectorXd previous_setpoints_;  // the last step's, while transitioning_
  Eigen::VectorXd used_torque_;
  double last_time_ = 0.0;
  bool started_ = false;
  bool calibrating_ = false;
  bool transitioning_ = false;
  double max_tracking_error_ = 0.0;
};

}  // namespace snake_dc::controller
