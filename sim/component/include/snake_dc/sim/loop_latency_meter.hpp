#pragma once
/// The simulator's loop latency: from publishing a module feedback to receiving the module command
/// that answers it (simulator -> HAL -> controller -> HAL -> simulator), wall clock, and in
/// realtime the feedback periods that ended unanswered. Pure: times are passed in. Not thread
/// safe (the component guards it with its mutex).

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace snake_dc::sim {

class LoopLatencyMeter {
 public:
  struct Stats {
    std::size_t cycles = 0;   ///< answered feedbacks counted
    double median_us = 0, p99_us = 0, max_us = 0;
    std::size_t missed = 0;   ///< realtime: feedback periods that ended unanswered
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
  static constexpr std::size_t kSlots = 64;  // sequences in flight remembered
  std::array<std::pair<std::uint64_t, double>, kSlots> published_{};  // sequence, publish time
  std::vector<double> latency_us_;
  std::size_t missed_ = 0;
  std::uint64_t last_answered_ = ~0ull;
  double warmup_s_ = 1.0;
};

}  // namespace snake_dc::sim
