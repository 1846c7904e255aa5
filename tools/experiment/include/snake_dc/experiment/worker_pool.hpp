#pragma once
/// Trials in parallel: forked worker processes (not threads: see trial_record.hpp) take the next
/// trial from a counter in shared memory, run it in-process and send progress lines and exact
/// result records back through a pipe.

#include <sys/types.h>

#include <functional>
#include <vector>

#include "snake_dc/experiment/closed_loop_trial.hpp"

namespace snake_dc::experiment {

struct WorkerCallbacks {
  /// After every worker is forked, with their process ids (start your threads here).
  std::function<void(const std::vector<pid_t>&)> started;
  std::function<void(double)> simulated;  ///< sim seconds done since the last call, any worker
  /// One per finished trial, with its result (metrics computed), from a reader thread per worker.
  std::function<void(const TrialResult&)> trial_done;
};

/// Runs `plan` in `jobs` worker processes; results in plan order, metrics computed. A trial whose
/// worker died carries an error. Call with no threads of your own running (it forks).
/// Throws std::runtime_error when a pipe, the shared counter or a worker cannot be created.
std::vector<TrialResult> run_trials_in_workers(const ExperimentConfig& config, const std::vector<TrialSpec>& plan,
                                               int jobs, const WorkerCallbacks& callbacks = {});

}  // namespace snake_dc::experiment
