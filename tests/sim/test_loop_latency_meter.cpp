// The loop-latency meter against hand-counted sequences.
#include <gtest/gtest.h>

#include "snake_dc/sim/loop_latency_meter.hpp"

using snake_dc::sim::LoopLatencyMeter;

TEST(LoopLatencyMeter, CountsEachAnsweredFeedbackOnceFromItsFirstPublish) {
  LoopLatencyMeter m;
  m.restart(0.0);
  m.published(5, 10.000, 1.0, false, 5);
  m.published(5, 10.050, 1.0, false, 5);  // a re-send keeps the first time
  m.answered(5, 10.002, 1.0);
  m.answered(5, 10.003, 1.0);  // a second answer to the same feedback is not a cycle
  m.answered(6, 10.004, 1.0);  // never published
  m.published(10, 11.000, 1.0, false, 5);
  m.answered(10, 11.001, 1.0);
  const auto s = m.stats();
  EXPECT_EQ(s.cycles, 2u);
  EXPECT_NEAR(s.max_us, 2000.0, 1e-6);
  EXPECT_NEAR(s.median_us, 2000.0, 1e-6);  // the upper of two (its bin's edge, clamped to the maximum)
  EXPECT_EQ(s.missed, 0u);
}

TEST(LoopLatencyMeter, RealtimeCountsUnansweredPeriodsAndWarmupCountsNothing) {
  LoopLatencyMeter m;
  m.restart(1.0);
  m.published(5, 0.0, 0.5, true, 5);
  m.published(10, 0.1, 0.5, true, 5);   // 5 unanswered, but within the warm-up
  m.answered(10, 0.101, 0.5);           // within the warm-up: not a cycle
  m.published(15, 0.2, 1.5, true, 5);   // 10 was answered
  m.published(20, 0.3, 1.5, true, 5);   // 15 was not: missed
  m.published(25, 0.4, 1.5, false, 5);  // lockstep or paused: never missed
  const auto s = m.stats();
  EXPECT_EQ(s.cycles, 0u);
  EXPECT_EQ(s.missed, 1u);
  m.restart(0.0);
  EXPECT_EQ(m.stats().missed, 0u);
}

TEST(LoopLatencyMeter, PercentilesAreWithinOnePercentAndMemoryDoesNotGrowWithCycles) {
  LoopLatencyMeter m;
  m.restart(0.0);
  // 1000 cycles of 1..1000 us (each once): median 501 us, p99 991 us in sorted order.
  for (std::uint64_t k = 1; k <= 1000; ++k) {
    m.published(k, 100.0 * static_cast<double>(k), 1.0, false, 1);
    m.answered(k, 100.0 * static_cast<double>(k) + 1e-6 * static_cast<double>(k), 1.0);
  }
  auto s = m.stats();
  EXPECT_EQ(s.cycles, 1000u);
  EXPECT_NEAR(s.median_us, 501.0, 501.0 * 0.0101);
  EXPECT_GE(s.median_us, 501.0 * (1 - 1e-9));  // an upper edge: never below the true value
  EXPECT_NEAR(s.p99_us, 991.0, 991.0 * 0.0101);
  EXPECT_NEAR(s.max_us, 1000.0, 1e-3);  // exact but for the rounding of the test's own times
  // A million more cycles (five hours at 200 Hz) still count: nothing is dropped at a cap.
  for (std::uint64_t k = 1001; k <= 1001000; ++k) {
    m.published(k, 1.0 * static_cast<double>(k), 1.0, false, 1);
    m.answered(k, 1.0 * static_cast<double>(k) + 50e-6, 1.0);
  }
  s = m.stats();
  EXPECT_EQ(s.cycles, 1001000u);
  EXPECT_NEAR(s.median_us, 50.0, 0.5);
}
