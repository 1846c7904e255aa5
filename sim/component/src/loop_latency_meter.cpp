#include "snake_dc/sim/loop_latency_meter.hpp"

#include <algorithm>

namespace snake_dc::sim {

namespace {
constexpr std::size_t kMaxSamples = std::size_t{1} << 20;  // ~1.5 h at 200 Hz; reserved up front
}  // namespace

void LoopLatencyMeter::restart(double warmup_s) {
  published_.fill({~0ull, 0.0});
  latency_us_.clear();
  latency_us_.reserve(kMaxSamples);
  missed_ = 0;
  last_answered_ = ~0ull;
  warmup_s_ = warmup_s;
}

void LoopLatencyMeter::published(std::uint64_t sequence, double now_s, double sim_s, bool realtime,
                                 std::uint64_t steps_per_period) {
  auto& slot = published_[sequence % kSlots];
  if (slot.first == sequence) return;  // a re-send keeps the first publish time
  // Realtime: the previous feedback's period ended; was it answered?
  if (realtime && sim_s >= warmup_s_ && sequence >= steps_per_period && sequence > 0) {
    const std::uint64_t previous = sequence - steps_per_period;
    if (last_answered_ != previous && published_[previous % kSlots].first == previous) ++missed_;
  }
  slot = {sequence, now_s};
}

void LoopLatencyMeter::answered(std::uint64_t sequence, double now_s, double sim_s) {
  const auto& slot = published_[sequence % kSlots];
  if (slot.first != sequence || last_answered_ == sequence) return;
  if (sim_s >= warmup_s_ && latency_us_.size() < latency_us_.capacity())
    latency_us_.push_back((now_s - slot.second) * 1e6);
  last_answered_ = sequence;
}

LoopLatencyMeter::Stats LoopLatencyMeter::stats() const {
  Stats s;
  s.missed = missed_;
  s.cycles = latency_us_.size();
  if (latency_us_.empty()) return s;
  std::vector<double> v = latency_us_;
  std::sort(v.begin(), v.end());
  s.median_us = v[v.size() / 2];
  s.p99_us = v[std::min(v.size() - 1, static_cast<std::size_t>(0.99 * static_cast<double>(v.size())))];
  s.max_us = v.back();
  return s;
}

}  // namespace snake_dc::sim
