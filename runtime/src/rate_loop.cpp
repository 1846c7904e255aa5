#include "snake_dc/runtime/rate_loop.hpp"

#include <chrono>
#include <cmath>

#include "snake_dc/runtime/steady_clock.hpp"

namespace snake_dc::runtime {

RateLoop::RateLoop(double period, Tick tick, Clock clock)
    : period_(period), tick_(std::move(tick)), clock_(std::move(clock)) {
  wall_ = !clock_;
  if (wall_) clock_ = steady_seconds;
  first_ = clock_() + period_;
  thread_ = std::thread([this] { run(); });
}

RateLoop::~RateLoop() { stop(); }

void RateLoop::stop() {
  running_ = false;
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

void RateLoop::run() {
  using Steady = std::chrono::steady_clock;
  const Clock& now_of = clock_;
  double next = first_;
  while (running_) {
    if (wall_) {
      std::this_thread::sleep_until(
          Steady::time_point(std::chrono::duration_cast<Steady::duration>(std::chrono::duration<double>(next))));
    } else {
      while (running_ && now_of() < next) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (!running_) break;
    const double now = now_of();
    // Periods that passed entirely while we were late are missed, not replayed.
    const double behind = std::floor((now - next) / period_);
    if (behind >= 1.0) {
      missed_ += static_cast<std::uint64_t>(behind);
      next += behind * period_;
    }
    tick_(now);
    ++ticks_;
    next += period_;
  }
}

}  // namespace snake_dc::runtime
