#pragma once
/// What an experiment leaves behind: trials.csv (one row per trial), trajectories/<label>.csv,
/// summary.json (per strategy: mean and standard deviation of the velocity over all trials,
/// per-pose means, mode switches, jams) for tools/plot_experiment.py (the paper's Fig. 6).

#include <string>
#include <vector>

#include "snake_dc/experiment/closed_loop_trial.hpp"

namespace snake_dc::experiment {

/// Per-strategy aggregate over its trials.
struct StrategySummary {
  controller::Strategy strategy = controller::Strategy::kNominal;
  int trials = 0, failed = 0;
  double mean_velocity = 0, std_velocity = 0;  ///< over trials (sample std), m/s
  double mean_displacement = 0;                ///< m
  std::vector<double> pose_mean_velocity;      ///< per pose, m/s
  double mean_mode_switches = 0, mean_jams = 0, mean_jammed_time = 0;
  double mode_fraction[3] = {0, 0, 0};    ///< share of window time in NC, PDC, NDC
  double mean_absition_peak[2] = {0, 0};  ///< mean over trials of the peak |absition|, lateral/dorsal, rad·s
  double mean_amplitude[2] = {0, 0};      ///< mean over trials of the mean window amplitude, rad
  double mean_self_contact_time = 0;      ///< s per trial with the body touching itself
  double mean_self_contact_episodes = 0;  ///< self-contact episodes per trial
  double mean_lift_time = 0;              ///< s per trial with a link off the ground (3D)
  double mean_roll_peak = 0;              ///< mean over trials of the peak |roll| of any link, rad (3D)
  double mean_amplitude_peak = 0;         ///< mean over trials of the peak lateral window amplitude, rad
};

std::vector<StrategySummary> summarize(const ExperimentConfig& config, const std::vector<TrialResult>& results);

/// Writes trials.csv, trajectories/ and summary.json into `dir` (created): the results alone, the
/// same bits for the same trials wherever and however they ran (no wall time, no job count).
void write_report(const std::string& dir, const ExperimentConfig& config, const std::vector<TrialResult>& results);

/// Writes timing.csv (wall seconds per trial) and timing.json (this run's wall time and jobs,
/// the trials' total) into `dir`: what the machine did, kept apart from the results.
void write_timing(const std::string& dir, const std::vector<TrialResult>& results, double wall_seconds, int jobs);

/// A table of the summaries for the terminal.
std::string summary_table(const std::vector<StrategySummary>& summaries);

}  // namespace snake_dc::experiment
