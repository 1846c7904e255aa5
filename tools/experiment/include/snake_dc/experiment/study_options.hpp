#pragma once
/// The command line that defines a study (the experiment file and what overrides it), the study
/// it resolves to, and study.json, which keeps it so that `merge` and `--resume` rebuild it.

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <string>
#include <vector>

#include "snake_dc/experiment/experiment_config.hpp"

namespace snake_dc::experiment {

/// A study that cannot be run as asked (snake_experiment exits 2 with what()).
struct StudyError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// What defines a study on the command line. study.json keeps them as arguments, so `merge` and
/// `--resume` rebuild exactly the same plan.
struct StudyOptions {
  std::string file;
  double duration = -1;
  double calibration_drift = -1;  ///< s of open-ground drift measured after the calibration; -1: the file's
  int poses = -1, trials = -1;
  std::string strategies;
  std::vector<std::string> overrides;
  long long pose_seed = -1, trial_seed = -1;
  bool dds = false, no_calibration = false;
  std::string calibrate_on;
  std::vector<double> position_fixes;  ///< period (s) and sigma (m), replacing the file's; empty: the file's
};

/// Adds the study's options and its positional experiment file to `app`.
void add_study_options(CLI::App& app, StudyOptions& o);

/// The options as a command line (the experiment file absolute), for study.json.
std::vector<std::string> study_arguments(const StudyOptions& o);

/// The experiment file with the options applied. Throws StudyError when they do not fit.
ExperimentConfig resolve_study(const StudyOptions& o);

/// study.json: the study's identity and the arguments that rebuild it.
std::string study_file_text(const ExperimentConfig& config, const StudyOptions& o);

}  // namespace snake_dc::experiment
