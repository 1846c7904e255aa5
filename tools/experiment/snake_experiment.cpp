// snake_experiment: the paper's comparison (Fig. 6) from an experiment file.
//   snake_experiment EXPERIMENT.yaml [--jobs N] [--output DIR | --dir DIR | --resume DIR]
//                    [--shard K/N] [--duration S] [--poses N] [--trials N] [--strategies nc,ds,...]
//                    [--pose-seed N] [--trial-seed N] [--dds] [--only INDEX] [--no-plots]
//                    [--calibrate-on WORLD | --no-calibration] [--calibrate-only]
//                    [-p NODE:key:=value]...   (--help lists them)
//   snake_experiment merge DIR... [--output DIR | --dir DIR] [--no-plots]
// Runs strategies x poses x trials, each config.duration s of sim time, in-process in N worker
// processes (default: one per core), or with --dds one after another through snake_launch (the
// full component stack over Fast DDS). Writes runs/experiments/<stamp>-<name>/ (or --dir DIR)
// with study.json, records/ (one exact record per finished trial, kept as it ends), trials.csv,
// trajectories/, summary.json, fig6.png and timing.csv/json (the wall times: the rest is the
// same bits wherever the trials ran); prints a summary table. --resume DIR runs the trials DIR
// has no record of (after Ctrl-C, a killed worker or a cancelled array task) with the same command
// line; --shard K/N runs every N-th trial of the plan (a cluster array task: tools/slurm/), and
// `merge` builds the study from the shards' folders, equal to a one-machine run bit for bit.
// -p adds a parameter override for a node of the launch (after the experiment's own), e.g.
// -p controller:lateral.stiffness:=2.0; --pose-seed/--trial-seed draw other poses and
// perturbations (judge a change on fresh seeds). --calibrate-on WORLD runs the paper's friction
// calibration on that open ground before the trials (the experiment file's `calibration:` does
// the same); --no-calibration skips the file's; --calibrate-only writes friction_offsets.yaml and
// open_ground.csv and runs no trial (a calibration file for launches: config/calibration/).
// The program is experiment::run_study and merge_studies (study_run.hpp); this file parses and runs.
#include <algorithm>
#include <iostream>
#include <string>
#include <thread>

#include "snake_dc/experiment/study_run.hpp"
#include "snake_dc/runtime/command_line.hpp"

using namespace snake_dc;
using namespace snake_dc::experiment;

int main(int argc, char** argv) {
  try {
    if (argc > 1 && std::string(argv[1]) == "merge") {
      MergeOptions m;
      CLI::App app(
          "Builds one study (trials.csv, summary.json, fig6.png, records/) from the folders of its shards "
          "(snake_experiment --shard K/N), equal to a one-machine run of the same study.",
          "snake_experiment merge");
      add_merge_options(app, m);
      if (auto code = runtime::parse_command_line(app, argc - 1, argv + 1)) return *code;
      return merge_studies(m);
    }
    StudyRunOptions r;
    r.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    CLI::App app(
        "The paper's comparison (Fig. 6): strategies x poses x trials of the experiment file, "
        "in-process in worker processes (or --dds through snake_launch), with a summary table. "
        "'snake_experiment merge DIR...' builds a study from its shards.",
        "snake_experiment");
    add_study_run_options(app, r);
    if (auto code = runtime::parse_command_line(app, argc, argv)) return *code;
    return run_study(r);
  } catch (const std::exception& e) {  // StudyError, and what the trials' folders threw
    std::cerr << "snake_experiment: " << e.what() << std::endl;
    return 2;
  }
}
