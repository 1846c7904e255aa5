#pragma once
/// An experiment file (config/experiments/*.yaml): the paper's comparison as data. Strategies x
/// initial poses x trials, each a run of a launch file's nodes for `duration` s of sim time.
///
/// A trial is the launch with a few parameter overrides: the simulator draws a random start pose
/// from `start_seed` (one per pose, the same for every strategy and trial) and its sensor noise
/// and pose jitter from `noise_seed` (one per pose and trial, the same for every strategy: the
/// strategies meet the same perturbations). The controller gets the strategy.

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "snake_dc/controller/types.hpp"
#include "snake_dc/launch/launch_spec.hpp"

namespace snake_dc::experiment {

/// What makes the trials of one pose differ.
struct Perturbation {
  double pose_jitter = 0.01;  ///< std of the start position jitter, m (heading: 2 rad/m of it)
  double angle_noise = 0.0;   ///< std of joint angle noise, rad
  double torque_noise = 0.0;  ///< std of sensed torque noise, N·m
};

/// When the robot counts as jammed: its geometric centre moved less than `distance` over the
/// last `window` seconds. A jam is one entry into that state.
struct JamCriterion {
  double window = 5.0;     ///< s
  double distance = 0.02;  ///< m
};

/// The paper's friction calibration (Sec. III-A): "several gait cycles on the ground" before the
/// trials. NC runs on `world` for `cycles` gait cycles; the offsets go to a file every trial loads.
/// The same run then goes on for `drift` s with the offsets applied: the peak |absition| there is
/// the calibration's drift budget on open ground (what the DS would see with nothing to push on).
struct OpenGroundCalibration {
  bool enabled = false;
  std::string world = "worlds/flat.yaml";  ///< the open ground (a world file)
  double cycles = 5.0;                     ///< gait cycles measured
  double drift = 60.0;                     ///< s of open ground after the calibration
};

/// A strategy switch at a sim time, for every trial (the paper's Fig. 3 switches NC -> PDC at 5 s,
/// NC at 14 s, NDC at 19 s, NC at 32 s by hand). In-process trials only.
struct StrategySwitch {
  double time = 0;  ///< s of sim time
  controller::Strategy strategy = controller::Strategy::kNominal;
};

/// A Traverse goal per trial (beyond the paper): at `start` s of sim time the controller's
/// TraverseGoal (the Traverse action's logic) is given a point at a distance and bearing from the
/// body's pose then, drawn per pose and trial from the noise seed (every strategy gets the same
/// goals); it steers the gait through the teleop on the odometry; the trial ends with the goal
/// (reached by the odometry, jammed) or at `duration`. Judged against the true chassis.
struct GoalTask {
  bool enabled = false;
  double distance_min = 0.5, distance_max = 1.0;  ///< m
  double bearing_min = -60, bearing_max = 60;     ///< deg from the heading at the start (> 0: left)
  double tolerance = 0.1;                         ///< m
  double start = 2.0;                             ///< s of sim time
  /// Where the goal's pose comes from: "odometry" (the controller's) or "truth" (the true
  /// chassis: what the controller's external pose input gives a lab with motion capture).
  std::string pose_source = "odometry";
};

/// A position sensor the robot does not have: every `period` s of sim time the true chassis'
/// position in odom, with Gaussian noise of `sigma` per axis (drawn from the trial's noise seed),
/// is given to the odometry's filter as the controller's external_pose input takes one (a
/// position without a heading: a UWB fix, a landmark seen by a camera). What sensor would close
/// the goals the joints alone do not reach (docs/goal_reaching.md "With position fixes").
/// In-process trials only.
struct PositionFixes {
  double period = 0.0;  ///< s between fixes; 0: none
  double sigma = 0.05;  ///< m, each axis
};

struct ExperimentConfig {
  std::string name;
  std::string file;           ///< where it was read from
  std::string launch_file;    ///< resolved path
  launch::LaunchSpec launch;  ///< nodes and their parameter files
  /// Experiment-wide parameter overrides per node name ("sim" -> {"world_file:=..."}).
  std::map<std::string, std::vector<std::string>> overrides;
  double duration = 120.0;  ///< s of sim time per trial
  std::vector<controller::Strategy> strategies;
  int poses = 5;
  std::uint64_t pose_seed = 1;   ///< pose k starts from seed pose_seed + k
  int trials = 4;                ///< per strategy and pose
  std::uint64_t trial_seed = 1;  ///< noise seed of (pose k, trial j): see trial_plan()
  Perturbation perturbation;
  JamCriterion jam;
  double sample_period = 0.02;           ///< trajectory sampling, s of sim time (= ground_truth_period)
  OpenGroundCalibration calibration;     ///< off: each trial calibrates as its parameter files say
  std::vector<StrategySwitch> schedule;  ///< switches after the trial's own strategy, increasing times
  GoalTask goal;                         ///< off: the gait crawls straight on
  PositionFixes position_fixes;          ///< off: the odometry from the joints alone
  /// Overrides per strategy, after the experiment's (the open-ground calibration file of the
  /// strategy's resting mode), per node name.
  std::map<controller::Strategy, std::map<std::string, std::vector<std::string>>> strategy_overrides;
};

/// Thrown for a bad experiment file: what() names the file, line, key and the expectation.
class ExperimentConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads an experiment file; the launch file and parameter files are found with
/// runtime::find_config_file. Throws ExperimentConfigError (or launch::LaunchSpecError).
ExperimentConfig load_experiment_config(const std::string& path);

/// One run of the plan.
struct TrialSpec {
  int index = 0;  ///< position in the plan
  controller::Strategy strategy = controller::Strategy::kNominal;
  int pose = 0, trial = 0;
  std::uint64_t start_seed = 0, noise_seed = 0;
};

/// Every trial, strategy-major: strategies x poses x trials.
std::vector<TrialSpec> trial_plan(const ExperimentConfig& config);

/// The parameter overrides of one trial per node name: the experiment's, then the trial's
/// (simulator: random_start, start_seed, noise_seed, pose_jitter, angle_noise, torque_noise,
/// ground_truth_period; controller: strategy). Both the in-process and the DDS paths use these.
std::map<std::string, std::vector<std::string>> trial_overrides(const ExperimentConfig& config, const TrialSpec& trial);

/// What node `executable` of the experiment's launch reads in `trial`: its parameter files and
/// its overrides (the launch file's, the experiment's, the trial's), under its full name.
struct NodeParameters {
  std::string fqn;                     ///< "/snake/controller"
  std::vector<std::string> files;      ///< parameter files, as the launch file names them
  std::vector<std::string> overrides;  ///< "key:=value", later ones win
};
/// Throws ExperimentConfigError when no node of the launch runs `executable`.
NodeParameters trial_node_parameters(const ExperimentConfig& config, const TrialSpec& trial,
                                     const std::string& executable);

/// A double as an override value: every bit kept, always read back as a double ("5.0", not "5").
std::string override_number(double value);

/// "ds_p2_t3" for file names.
std::string trial_label(const TrialSpec& trial);

}  // namespace snake_dc::experiment
