#pragma once
/// The simulator's loop latency: from publishing a module feedback to receiving the module command
/// that answers it (simulator -> HAL -> controller -> HAL -> simulator), wall clock, and in
/// realtime the feedback periods that ended unanswered. Pure: times are passed in. Not thread
/// safe (the component guards it with its mutex). Latencies go into a log histogram of 1 %
/// wide bins from 1 us to 100 s: constant memory however long the run (a soak showed a vector
/// of every cycle growing the simulator by 5.5 MiB an hour), median and p99 to 1 %.

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace snake_dc::sim {

class LoopLatencyMeter {
 public:
  struct Stats {
    std::size_t cycles = 0;            ///< answered feedbacks counted
    double median_us = 0, p99_us = 0;  ///< upper edges of their 1 % bins (never above max_us)
    double max_us = 0;                 ///< exact
    std::size_t missed = 0;            ///< realtime: feedback periods that ended unanswered
  };

  /// Forgets everything; cycles before `warmup_s` of sim time will not count.
  void restart(double warmup_s);
  /// Feedback `sequence` was published at wall time `now_s` (s), sim time `sim_s`. A re-send keeps
  /// its first time. With `realtime`, the feedback `steps_per_period` before it that was published
  /// and not answered counts as missed.
  void published(std::uint64_t sequence, double now_s, double sim_s, bool realtime, std::uint64_t steps_per_period);
  /// The command answering `sequence` arrived at wall time `now_s`; counted once per sequence.
  void answered(std::uint64_t sequence, double now_s, double sim_s);
  Stats stats() const;

 private:
  static constexpr std::size_t kSlots = 64;                           // sequences in flight remembered
  std::array<std::pair<std::uint64_t, double>, kSlots> published_{};  // sequence, publish time
  static constexpr std::size_t kBins = 2400;                          // 1.01^2400 us > 100 s
  std::vector<std::uint64_t> histogram_ = std::vector<std::uint64_t>(kBins, 0);
  std::size_t cycles_ = 0;
  double max_us_ = 0.0;
  std::size_t missed_ = 0;
  std::uint64_t last_answered_ = ~0ull;
  double warmup_s_ = 1.0;
};

}  // namespace snake_dc::sim
