// The participant ids a run hands to its processes, in slots: never-used slots first, then clean
// exits' slots longest ago first, never a crashed process's; -1 when none is left.
#include <gtest/gtest.h>

#include <stdexcept>

#include "snake_dc/launch/participant_ids.hpp"

using snake_dc::launch::ParticipantIds;

TEST(ParticipantIds, TheDefaultPoolIsTwelveSlotsOfTwoFrom8To31LowestFirst) {
  ParticipantIds ids(2);
  for (int expected = 8; expected <= 30; expected += 2) EXPECT_EQ(ids.take(), expected);
  EXPECT_EQ(ids.take(), -1);  // all in use: Fast DDS picks
}

TEST(ParticipantIds, ASlotThatDoesNotFitIsNotHandedOut) {
  ParticipantIds ids(3, 0, 7);  // 0-2, 3-5; 6-7 too short
  EXPECT_EQ(ids.take(), 0);
  EXPECT_EQ(ids.take(), 3);
  EXPECT_EQ(ids.take(), -1);
}

TEST(ParticipantIds, ACleanExitsSlotComesBackOnlyAfterEveryFreshOneLongestAgoFirst) {
  ParticipantIds ids(1, 0, 3);
  EXPECT_EQ(ids.take(), 0);
  EXPECT_EQ(ids.take(), 1);
  ids.release(1, true);
  ids.release(0, true);
  EXPECT_EQ(ids.take(), 2);  // fresh ones before either
  EXPECT_EQ(ids.take(), 3);
  EXPECT_EQ(ids.take(), 1);  // released first
  EXPECT_EQ(ids.take(), 0);
  EXPECT_EQ(ids.take(), -1);
}

TEST(ParticipantIds, ACrashedProcesssSlotIsNeverHandedOutAgain) {
  ParticipantIds ids(2, 4, 7);
  EXPECT_EQ(ids.take(), 4);
  EXPECT_EQ(ids.take(), 6);
  ids.release(4, false);
  ids.release(6, true);
  EXPECT_EQ(ids.take(), 6);
  EXPECT_EQ(ids.take(), -1);
  ids.release(6, false);
  EXPECT_EQ(ids.take(), -1);
}

TEST(ParticipantIds, ReleasingASlotNotHandedOutChangesNothing) {
  ParticipantIds ids(1, 0, 0);
  ids.release(-1, true);  // a process Fast DDS placed
  ids.release(0, true);   // not taken yet
  EXPECT_EQ(ids.take(), 0);
  ids.release(0, true);
  ids.release(0, true);  // twice: once back in the pool
  EXPECT_EQ(ids.take(), 0);
  EXPECT_EQ(ids.take(), -1);
}

TEST(ParticipantIds, AnEmptyOrNegativeRangeIsRefused) {
  EXPECT_THROW(ParticipantIds(1, 4, 3), std::invalid_argument);
  EXPECT_THROW(ParticipantIds(0, 0, 3), std::invalid_argument);
  EXPECT_THROW(ParticipantIds(5, 0, 3), std::invalid_argument);
  try {
    ParticipantIds ids(2, -1, 3);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "participant ids: expected slots of at least 1 id within 0 <= lowest <= highest, got 2 per process "
                 "in -1..3");
  }
}
