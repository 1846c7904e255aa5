#pragma once
/// A periodic callback on its own thread, on wall time or on a given clock (node time: /clock
/// under use_sim_time, so a paused simulation pauses the loop).

#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>

namespace snake_dc::runtime {

class RateLoop {
 public:
  using Clock = std::function<double()>;  ///< seconds, monotonic non-decreasing
  using Tick = std::function<void(double now)>;

  /// Calls `tick` every `period` seconds of `clock` (null: the steady wall clock, slept on; else
  /// polled every millisecond). A cycle that comes later than the next one's start is counted as
  /// missed and skipped, not replayed. Starts at once; stops on destruction.
  RateLoop(double period, Tick tick, Clock clock = nullptr);
  ~RateLoop();
  RateLoop(const RateLoop&) = delete;
  RateLoop& operator=(const RateLoop&) = delete;

  void stop();
  std::uint64_t ticks() const { return ticks_.load(); }
  std::uint64_t missed() const { return missed_.load(); }

 private:
  void run();
  double period_;
  Tick tick_;
  Clock clock_;
  bool wall_ = false;  // no clock given: the steady clock, slept on instead of polled
  double first_;       // first deadline, taken in the constructor (not racing the thread start)
  std::atomic<bool> running_{true};
  std::atomic<std::uint64_t> ticks_{0};
  std::atomic<std::uint64_t> missed_{0};
  std::thread thread_;
};

}  // namespace snake_dc::runtime
