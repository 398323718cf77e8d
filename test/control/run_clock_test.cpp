// RunClock: which states a controller answers, by their stamps, run ids and arrival times.
#include <cstdint>

#include <gtest/gtest.h>

#include "gravcomp/control/run_clock.hpp"

namespace {
using gravcomp::control::RunClock;
using gravcomp::control::RunClockSettings;
using V = RunClock::Verdict;

RunClockSettings settings(int confirm = 3) {
  RunClockSettings s;
  s.confirm_states = confirm;
  return s;  // 5 ms slack, 20x rate, 50 ms silence, 50 ms trajectory steps
}

// A live robot at 1 kHz, its stamps equal to its arrival times, from `from` to `to` us.
int live(RunClock& clock, std::int64_t from, std::int64_t to, std::int64_t run = 1) {
  int followed = 0;
  for (std::int64_t t = from; t <= to; t += 1000) {
    const V v = clock.judge(t, run, t);
    followed += v == V::Continue || v == V::Resync || v == V::Restart;
  }
  return followed;
}

TEST(RunClock, TheFirstStateStartsARunAndTheClockGoesForward) {
  RunClock clock(settings());
  EXPECT_EQ(clock.judge(5000, 1, 0), V::Restart);
  EXPECT_EQ(clock.runMicros(), 0);
  EXPECT_EQ(clock.judge(6000, 1, 1000), V::Continue);
  EXPECT_EQ(clock.judge(6000, 1, 1100), V::Repeat);
  EXPECT_EQ(clock.judge(5500, 1, 1200), V::Older);
  EXPECT_EQ(clock.judge(206000, 1, 11000), V::Continue) << "5 ms + 20 x 10 ms";
  EXPECT_EQ(clock.runMicros(), 1000 + 50000) << "the trajectory moves at most 50 ms a state";
  EXPECT_EQ(clock.judge(2000000, 1, 11100), V::Pending) << "too far for 0.1 ms";
}

TEST(RunClock, ALockstepRobotMayRunFasterThanTheController) {
  RunClock clock(settings());
  ASSERT_EQ(clock.judge(0, 1, 0), V::Restart);
  std::int64_t now = 0;
  for (int k = 1; k <= 1000; ++k) {
    now += 100;  // 1 ms of robot time every 0.1 ms
    ASSERT_EQ(clock.judge(1000 * k, 1, now), V::Continue) << k;
  }
}

TEST(RunClock, ARobotThatPausedGoesOnWhereItIs) {
  RunClock clock(settings());
  ASSERT_EQ(live(clock, 0, 100000), 101);
  EXPECT_EQ(clock.judge(9100000, 1, 9100000), V::Continue) << "paused 9 s on both clocks";
  EXPECT_EQ(clock.runMicros(), 100000 + 50000);
}

TEST(RunClock, ANewRunIdNeedsConsecutiveStatesAndASilentCurrentRun) {
  RunClock clock(settings());
  ASSERT_EQ(live(clock, 0, 1000000), 1001);
  EXPECT_EQ(clock.judge(0, 2, 1060000), V::Pending);
  EXPECT_EQ(clock.judge(0, 2, 1060001), V::Pending) << "a copy in a burst is no evidence";
  EXPECT_EQ(clock.judge(0, 2, 1160000), V::Pending);  // a lockstep robot saying its first state again
  EXPECT_EQ(clock.judge(0, 2, 1260000), V::Restart);
  EXPECT_EQ(clock.runMicros(), 0);
  EXPECT_EQ(clock.judge(1000, 2, 1261000), V::Continue);
  EXPECT_EQ(clock.judge(1001000, 1, 1262000), V::Pending) << "the old run does not come back by itself";
  EXPECT_EQ(clock.judge(2000, 2, 1263000), V::Continue);
  EXPECT_EQ(clock.takeDiscarded(), 1);
}

TEST(RunClock, ARealTimeRestartIsFollowedAtOnceAfterTheSilence) {
  RunClock clock(settings());
  ASSERT_EQ(live(clock, 0, 500000), 501);
  // The robot died at 0.5 s; its successor starts its clock at 0 at 0.8 s.
  EXPECT_EQ(clock.judge(0, 2, 800000), V::Pending);
  EXPECT_EQ(clock.judge(1000, 2, 801000), V::Pending);
  EXPECT_EQ(clock.judge(2000, 2, 802000), V::Restart);
  EXPECT_EQ(clock.judge(3000, 2, 803000), V::Continue);
  EXPECT_EQ(clock.takeDiscarded(), 0);
}

TEST(RunClock, BurstsOfForgeriesNeverTakeOverALiveRobot) {
  RunClock clock(settings());
  ASSERT_EQ(live(clock, 0, 100000), 101);
  for (int k = 0; k < 100; ++k) EXPECT_NE(clock.judge(INT64_MAX - k, 1, 100100 + k), V::Restart);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(clock.judge(5 + k, 777, 100300 + k), V::Pending) << "the live run is not silent";
  EXPECT_EQ(live(clock, 101000, 200000), 100);
}

TEST(RunClock, OneForgedStepLocksTheRobotOutForAFewStatesAtMost) {
  RunClock clock(settings());
  ASSERT_EQ(live(clock, 0, 100000), 101);
  // Two forged states just inside the window, then live states older than them: three of those
  // in a row and the track is theirs again.
  ASSERT_EQ(clock.judge(105000, 1, 100100), V::Continue);
  ASSERT_EQ(clock.judge(109900, 1, 100200), V::Continue);
  EXPECT_EQ(clock.judge(101000, 1, 101000), V::Older);
  EXPECT_EQ(clock.judge(102000, 1, 102000), V::Older);
  EXPECT_EQ(clock.judge(103000, 1, 103000), V::Resync);
  EXPECT_EQ(live(clock, 104000, 1104000), 1001);
}

TEST(RunClock, AForgedFarFutureSequenceIsUndoneByTheLiveRobot) {
  RunClock clock(settings());
  ASSERT_EQ(live(clock, 0, 100000), 101);
  for (int k = 0; k < 3; ++k) clock.judge(1000000000000 + k * 1000, 1, 100100 + k);  // three that continue one another
  EXPECT_EQ(clock.lastUtime(), 1000000002000) << "they took the track";
  const std::int64_t micros = clock.runMicros();
  EXPECT_EQ(clock.judge(101000, 1, 101000), V::Older);
  EXPECT_EQ(clock.judge(102000, 1, 102000), V::Older);
  EXPECT_EQ(clock.judge(103000, 1, 103000), V::Resync);
  EXPECT_EQ(clock.runMicros(), micros) << "no trajectory jump either way";
  EXPECT_EQ(live(clock, 104000, 300000), 197);
}

TEST(RunClock, ALockstepRobotRecoversFromAForgedStepByRepeatingItself) {
  RunClock clock(settings());
  ASSERT_EQ(clock.judge(0, 1, 0), V::Restart);
  ASSERT_EQ(clock.judge(1000, 1, 100), V::Continue);
  ASSERT_EQ(clock.judge(5000, 1, 150), V::Continue);  // forged
  // The robot waits for the answer to its state 2000, saying it again every 0.1 s.
  EXPECT_EQ(clock.judge(2000, 1, 200), V::Older);
  EXPECT_EQ(clock.judge(2000, 1, 100200), V::Older);
  EXPECT_EQ(clock.judge(2000, 1, 200200), V::Resync);
  EXPECT_EQ(clock.judge(3000, 1, 200300), V::Continue);
}

TEST(RunClock, ConfirmingWithOneStateAcceptsEveryRestartOnceSilent) {
  RunClock clock(settings(1));
  ASSERT_EQ(clock.judge(0, 1, 0), V::Restart);
  EXPECT_EQ(clock.judge(0, 2, 10000), V::Pending) << "the current run spoke 10 ms ago";
  EXPECT_EQ(clock.judge(0, 2, 60000), V::Restart);
}

TEST(RunClock, NoStampOverflows) {
  RunClock clock(settings());
  ASSERT_EQ(clock.judge(INT64_MIN + 1, 1, 0), V::Restart);
  EXPECT_EQ(clock.judge(INT64_MAX, 1, INT64_MAX), V::Continue);
  EXPECT_EQ(clock.judge(INT64_MIN, 1, INT64_MIN), V::Older);
  EXPECT_GE(clock.runMicros(), 0);
}
}  // namespace
