#pragma once
/// A TrialResult as text, exact to the last bit (17 significant digits): how snake_experiment's
/// worker processes hand their results to the parent. Workers are processes, not threads:
/// DART 6.12's ODE collision detector is not safe with separate worlds in separate threads
/// (seen here: ODE's "aabbBound" assertion in collide() under two threads, never with one).

#include <istream>
#include <string>

#include "snake_dc/experiment/closed_loop_trial.hpp"

namespace snake_dc::experiment {

/// The record of `result`, starting with a line "R <index>" and ending with a line "end".
std::string encode_trial_record(const TrialResult& result);

/// Reads one record (after its "R <index>" line has been read and is passed as `first_line`).
/// Fills everything encode_trial_record wrote; the metrics are recomputed by the caller. False
/// when the text is not a complete record.
bool decode_trial_record(const std::string& first_line, std::istream& in, TrialResult& result);

}  // namespace snake_dc::experiment
