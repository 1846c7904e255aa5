#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <vector>

#include "../helpers/test_support.hpp"
#include "snake_dc/runtime/rate_loop.hpp"

using snake_dc::runtime::RateLoop;
using snake_dc::test::wait_until;

TEST(RateLoop, FollowsAGivenClockCountsMissedCyclesAndStopsWhenItStops) {
  std::atomic<double> clock{0.0};
  std::mutex m;
  std::vector<double> ticks;
  RateLoop loop(
      0.01,
      [&](double now) {
        std::lock_guard<std::mutex> lock(m);
        ticks.push_back(now);
      },
      [&] { return clock.load(); });
  clock = 0.005;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(loop.ticks(), 0u);  // the clock did not reach the first period
  clock = 0.0105;
  ASSERT_TRUE(wait_until([&] { return loop.ticks() == 1; }));
  clock = 0.0505;  // jumps over three whole periods
  ASSERT_TRUE(wait_until([&] { return loop.ticks() == 2; }));
  EXPECT_EQ(loop.missed(), 3u);
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(loop.ticks(), 2u);  // a paused clock (paused simulation) pauses the loop
  loop.stop();
  std::lock_guard<std::mutex> lock(m);
  EXPECT_DOUBLE_EQ(ticks[0], 0.0105);
}

TEST(RateLoop, WallClockTicks) {
  std::atomic<int> n{0};
  RateLoop loop(0.005, [&](double) { ++n; });
  ASSERT_TRUE(wait_until([&] { return n.load() >= 10; }, std::chrono::milliseconds(5000)));
  loop.stop();
  const int after = n.load();
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(n.load(), after);  // stopped means stopped
}
