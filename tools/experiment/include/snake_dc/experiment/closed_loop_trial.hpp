#pragma once
/// One trial of an experiment, two ways:
///  - in this process: the simulator core, the HAL core and the controller core called in the
///    order the components call them in lockstep (simulator feedback -> HAL joint states ->
///    controller step -> HAL limits -> simulator command -> one control period of physics), built
///    by the components' own setup functions from the same parameter files. No DDS: fast, and
///    independent trials run in parallel.
///  - through DDS: snake_launch runs the component processes in lockstep; the trajectory is read
///    back from the run's ground_truth.csv.
/// For the same trial both give the same trajectory (tests/experiment).

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "snake_dc/experiment/experiment_config.hpp"
#include "snake_dc/experiment/trial_metrics.hpp"

namespace snake_dc::experiment {

/// A link counts as off the ground when its lowest point is this high, m.
constexpr double kLiftHeight = 0.005;

struct TrialResult {
  TrialSpec spec;
  std::string error;                                   ///< empty when the trial ran
  double start_x = 0, start_y = 0, start_heading = 0;  ///< the start pose used (head), m, rad
  std::vector<TrajectorySample> trajectory;            ///< geometric centre every sample_period
  /// The lateral plane's A_d at each trajectory sample: the windows' amplitudes weighted by how
  /// much of each is on the body, rad (in-process only; empty through DDS).
  std::vector<double> amplitude_trace;
  TrialMetrics metrics;
  std::uint64_t mode_switches = 0;               ///< window mode changes, both planes (in-process only)
  double mode_time[3] = {0, 0, 0};               ///< window-seconds on the body in NC, PDC, NDC (in-process only)
  double lateral_offset = 0, dorsal_offset = 0;  ///< friction offsets used, rad (in-process only)
  double absition_peak[2] = {0, 0};   ///< largest |absition| of any window, lateral/dorsal, rad·s (in-process only)
  double mean_amplitude[2] = {0, 0};  ///< window amplitude averaged over window time on the body, rad (in-process only)
  std::uint64_t rejected_commands = 0;  ///< commands the simulator refused
  double self_contact_time = 0;  ///< s with the body touching itself, sampled per control period (in-process only)
  /// How the body moved out of the plane and onto itself (in-process only; sampled per control
  /// period; planar worlds: roll and lift stay 0).
  struct BodyMotion {
    int self_contact_episodes = 0;  ///< entries into self-contact
    double lift_time = 0;           ///< s with some link's lowest point over kLiftHeight above the ground
    double roll_peak = 0;           ///< largest |roll| of any link, rad (a link's lateral axis out of the ground plane)
    double roll_mean = 0;           ///< |roll| averaged over links and time, rad
    double amplitude_peak = 0;      ///< largest lateral window amplitude on the body, rad
    double heading_change =
        0;  ///< the body's heading (geometry::body_heading), unwrapped end - start, rad (> 0: counter-clockwise)
    double roll_travel = 0;  ///< the links' rotation about their long axes, unwrapped, mean of links, rad
  } body;
  /// The controller's odometry (controller::BodyOdometry from the HAL's joint states and IMUs)
  /// against the true virtual chassis at the trial's end (in-process only).
  struct Odometry {
    double position_error = 0;  ///< |estimated - true displacement| of base_link in the ground plane, m
    double heading_error = 0;   ///< estimated - true heading of base_link, wrapped, rad
    double travel = 0;          ///< the true base_link's path length in the ground plane, m
    /// Of the samples (one per second), the share whose true position was inside the estimate's
    /// 2-sigma ellipse (squared Mahalanobis distance <= 4).
    double coverage = 0;
    double sigma = 0;  ///< the estimate's position sigma at the end, sqrt of the largest eigenvalue, m
  } odometry;
  /// The trial's Traverse goal (GoalTask; in-process only), judged against the true chassis.
  struct Goal {
    bool sent = false;
    std::string outcome;            ///< "reached", "jammed", "timed_out" (by the goal's own rules), "" not sent
    double distance = 0;            ///< m to the target when sent
    double bearing = 0;             ///< deg from the heading when sent
    double time = 0;                ///< s from sent to the end
    double odometry_remaining = 0;  ///< m: what the odometry says is left at the end
    double true_remaining = 0;      ///< m: the true chassis' distance to the target at the end
    double true_closest = 0;        ///< m: its smallest distance to the target during the goal
    double true_path = 0;  ///< m: its path length during the goal, sampled every 1 s (the gait's sway left out)
  } goal;
  double sim_seconds = 0;  ///< simulated
  double wall_seconds = 0;
};

/// Runs `trial` in-process for config.duration s of sim time. `progress` (optional) gets the sim
/// time now and then.
TrialResult run_trial_in_process(const ExperimentConfig& config, const TrialSpec& trial,
                                 const std::function<void(double)>& progress = {});

/// The open-ground calibration's outcome (see OpenGroundCalibration).
struct CalibrationRun {
  std::string file;                     ///< the friction offsets written (controller calibration file)
  TrialResult run;                      ///< the open-ground run; absition_peak: the drift budget
  std::vector<double> region_drift[2];  ///< peak |absition| per body region after calibration, rad·s
};

/// Runs the experiment's open-ground calibration in-process (fixed start on the calibration world,
/// the controller under `strategy`, which calibrates in its resting mode) and writes the offsets
/// to `file`. Throws std::runtime_error when the run fails.
CalibrationRun run_open_ground_calibration(const ExperimentConfig& config, const std::string& file,
                                           controller::Strategy strategy = controller::Strategy::kNominal);

/// The controller overrides that make the trials of `strategy` load `file` (friction_calibration:=file).
void use_calibration_file(ExperimentConfig& config, controller::Strategy strategy, const std::string& file);

/// Runs `trial` through snake_launch (`snake_launch` is its path) in namespace `ns`, writing the
/// run into `output_dir`. The metrics come from the recorded ground truth. `record`: the run
/// folder also gets run.mcap and run.mp4 (otherwise --no-bag --no-video: a study needs neither).
TrialResult run_trial_through_dds(const ExperimentConfig& config, const TrialSpec& trial,
                                  const std::string& snake_launch, const std::string& output_dir, const std::string& ns,
                                  bool record = false);

}  // namespace snake_dc::experiment
