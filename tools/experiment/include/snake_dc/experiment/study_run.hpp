#pragma once
/// The two things snake_experiment does: run a study (all of its plan, a shard, one trial, or
/// the trials a folder has no record of) and merge the folders of a study's shards into one.
/// Each writes the experiment folder (records/, trials.csv, summary.json, fig6.png, timing).

#include <CLI/CLI.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "snake_dc/experiment/study_options.hpp"

namespace snake_dc::experiment {

/// snake_experiment's command line for a run.
struct StudyRunOptions {
  StudyOptions study;
  int jobs = 1;                             ///< worker processes
  std::string output = "runs/experiments";  ///< parent of a new experiment folder
  std::string exact, resume, shard;         ///< --dir, --resume, --shard K/N ("" : not given)
  int only = -1, video = -1;                ///< one trial of the plan (-1: all)
  bool plots = true, calibrate_only = false;
};

/// Adds the run's options (the study's and --jobs, --output, --dir, ...) to `app`.
void add_study_run_options(CLI::App& app, StudyRunOptions& o);

/// Runs the study. 0, or 1 when a trial failed; throws StudyError when it cannot run as asked.
int run_study(const StudyRunOptions& options);

/// The experiment's open-ground calibration before its trials (one per resting mode in the plan:
/// NC for nc and ds, PDC for pdc and ds_pdc, NDC for ndc), written into `dir`
/// (friction_offsets_<mode>.yaml, open_ground.csv); the trials of each strategy then load its
/// offsets (`config` is changed so). Throws StudyError when a calibration fails.
void calibrate_study(ExperimentConfig& config, const std::filesystem::path& dir);

/// snake_experiment merge's command line.
struct MergeOptions {
  std::vector<std::string> folders;  ///< the shards' experiment folders
  std::string output = "runs/experiments", exact;
  bool plots = true;
};

/// Adds merge's options and its positional folders to `app`.
void add_merge_options(CLI::App& app, MergeOptions& o);

/// Builds the study of the shards' folders (equal to a one-machine run). 0, or 1 when a trial
/// failed; throws StudyError for folders that are not one study's shards.
int merge_studies(const MergeOptions& options);

}  // namespace snake_dc::experiment
