#include "snake_dc/sim/loop_latency_meter.hpp"

#include <algorithm>
#include <cmath>

namespace snake_dc::sim {

namespace {
constexpr double kBinGrowth = 1.01;  // each bin 1 % wider than the one below; bin 0 holds <= 1 us

std::size_t bin_of(double us, std::size_t bins) {
  if (!(us > 1.0)) return 0;
  return std::min(bins - 1, static_cast<std::size_t>(std::ceil(std::log(us) / std::log(kBinGrowth))));
}

double upper_edge(std::size_t bin) { return std::pow(kBinGrowth, static_cast<double>(bin)); }
}  // namespace

void LoopLatencyMeter::restart(double warmup_s) {
  published_.fill({~0ull, 0.0});
  std::fill(histogram_.begin(), histogram_.end(), 0);
  cycles_ = 0;
  max_us_ = 0.0;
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
  if (sim_s >= warmup_s_) {
    const double us = (now_s - slot.second) * 1e6;
    ++histogram_[bin_of(us, kBins)];
    ++cycles_;
    max_us_ = std::max(max_us_, us);
  }
  last_answered_ = sequence;
}

LoopLatencyMeter::Stats LoopLatencyMeter::stats() const {
  Stats s;
  s.missed = missed_;
  s.cycles = cycles_;
  if (cycles_ == 0) return s;
  // The value of 0-based rank k in sorted order: the upper edge of the bin holding it.
  auto at_rank = [&](std::size_t k) {
    std::size_t seen = 0;
    for (std::size_t b = 0; b < kBins; ++b) {
      seen += histogram_[b];
      if (seen > k) return std::min(upper_edge(b), max_us_);
    }
    return max_us_;
  };
  s.median_us = at_rank(cycles_ / 2);
  s.p99_us = at_rank(std::min(cycles_ - 1, static_cast<std::size_t>(0.99 * static_cast<double>(cycles_))));
  s.max_us = max_us_;
  return s;
}

}  // namespace snake_dc::sim
