#pragma once
/// A study's status line while it runs: a bar on a terminal (redrawn), a line every 10 %
/// otherwise (logs, CI), with the trials done, sim time, RTF, elapsed time and ETA.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <string>

namespace snake_dc::experiment {

/// "1m05s" from 65 s, "42s" under a minute.
std::string format_duration(double s);

/// One status line: a bar on a terminal (redrawn), a line every 10% otherwise (logs, CI).
class StudyProgress {
 public:
  StudyProgress(std::size_t trials, double total_sim);
  /// Trials finished before this run (--resume): counted as done, not in the rate.
  void already_done(std::size_t trials, double sim) {
    done_ += trials;
    sim_before_ = sim;
  }
  void add_sim(double seconds) { sim_.fetch_add(static_cast<long long>(seconds * 1000.0)); }
  void trial_done() { ++done_; }
  /// Prints the line (on stderr); `final` always prints and ends it.
  void print(bool final = false);

 private:
  std::size_t trials_;
  double total_;
  bool tty_;
  std::atomic<long long> sim_{0};
  std::atomic<std::size_t> done_{0};
  double sim_before_ = 0;
  int last_decile_ = -1;
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

}  // namespace snake_dc::experiment
