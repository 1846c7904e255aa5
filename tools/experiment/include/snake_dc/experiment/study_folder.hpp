#pragma once
/// A study's folder as the unit of resuming and scale-out: study.json says which study it is (what
/// fixes the plan and the trials, nothing about the machine), records/ keeps each finished trial
/// exactly (trial_record.hpp), written whole or not at all, as soon as it ends. A run that stops
/// (Ctrl-C, a killed worker, a cancelled array task) keeps what it finished; --resume runs the
/// rest; a shard K/N runs every N-th trial; merge puts the shards' records together. Reports are
/// made from records only, so a merged study equals a one-machine run bit for bit.

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "snake_dc/experiment/closed_loop_trial.hpp"

namespace snake_dc::experiment {

class StudyFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One slice of a plan: trials whose plan position p has p % count == index - 1 (1-based index).
struct Shard {
  int index = 1;  ///< 1..count
  int count = 1;
};

/// Parses "K/N" (1 <= K <= N). Throws StudyFolderError naming what was expected.
Shard parse_shard(const std::string& text);

/// The trials of `plan` in `shard`, in plan order.
std::vector<TrialSpec> shard_of(const std::vector<TrialSpec>& plan, const Shard& shard);

/// study.json's text for `config` (the experiment as resolved from its file and the command line),
/// run in-process or through DDS (`dds`).
std::string study_identity(const ExperimentConfig& config, bool dds);

/// Writes study.json into `dir` (creating it), or, when one is there, checks it is the same study;
/// throws StudyFolderError naming the first key that differs otherwise.
void claim_study_folder(const std::string& dir, const std::string& identity);

/// Saves `result` as records/<index>.txt in `dir` (a temporary file renamed into place: a record
/// is whole or absent).
void save_trial_record(const std::string& dir, const TrialResult& result);

/// The records in `dir`/records by trial index. Throws StudyFolderError for a record that does
/// not read (naming the file).
std::map<int, TrialResult> load_trial_records(const std::string& dir);

/// The results of `plan` from the records of `dirs` (each a folder of the same study: its
/// study.json must equal the first's), in plan order, metrics computed. Throws StudyFolderError
/// naming the trials that no folder has, or a trial that two folders have with different results.
std::vector<TrialResult> merge_trial_records(const std::vector<std::string>& dirs, const ExperimentConfig& config,
                                             const std::vector<TrialSpec>& plan);

}  // namespace snake_dc::experiment
