// RunClock: which states a controller answers, by their stamps, run ids and arrival times.
#include <cstdint>

#include <gtest/gtest.h>

#include "gravcomp/control/run_clock.hpp"

namespace {
using gravcomp::control::RunClock;
using gravcomp::control::RunClockSettings;
using V = RunClock::Arrival;

RunClockSettings settings(int confirm = 3) {
  RunClockSettings s;
  s.confirm_states = confirm;
  return s;  // 5 ms slack, 20x rate, copies 50 ms apart, 250 ms silence, 50 ms trajectory steps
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
  EXPECT_EQ(clock.judge(0, 2, 1260000), V::Pending) << "three, but spanning only 0.2 s of the 0.25 s";
  EXPECT_EQ(clock.judge(0, 2, 1360000), V::Restart);
  EXPECT_EQ(clock.runMicros(), 0);
  EXPECT_EQ(clock.judge(1000, 2, 1361000), V::Continue);
  EXPECT_EQ(clock.judge(1001000, 1, 1362000), V::Pending) << "the old run does not come back by itself";
  EXPECT_EQ(clock.judge(2000, 2, 1363000), V::Continue);
  EXPECT_EQ(clock.takeDiscarded(), 1);
}

TEST(RunClock, ARealTimeRestartIsFollowedOnceItHasTalkedForTheSilence) {
  RunClock clock(settings());
  ASSERT_EQ(live(clock, 0, 500000), 501);
  // The robot died at 0.5 s; its successor starts its clock at 0 at 0.8 s, and is followed once
  // its own states span the 250 ms a burst of forgeries cannot.
  for (int k = 0; k < 250; ++k) ASSERT_EQ(clock.judge(1000 * k, 2, 800000 + 1000 * k), V::Pending) << k;
  EXPECT_EQ(clock.judge(250000, 2, 1050000), V::Restart);
  EXPECT_EQ(clock.judge(251000, 2, 1051000), V::Continue);
  EXPECT_EQ(clock.takeDiscarded(), 0);
}

TEST(RunClock, ALockstepRobotWaitingForItsAnswerIsStillTalking) {
  // Lockstep: 1 ms of robot time every 0.2 ms. A forged step locks it out; it repeats its state
  // every 0.1 s; a forged new run between its repeats must not take over, because it is heard.
  RunClock clock(settings());
  std::int64_t t = 0, now = 0;
  ASSERT_EQ(clock.judge(t, 1, now), V::Restart);
  for (int k = 0; k < 100; ++k) ASSERT_EQ(clock.judge(t += 1000, 1, now += 200), V::Continue);
  ASSERT_EQ(clock.judge(t + 5000, 1, now + 100), V::Continue);  // forged
  EXPECT_EQ(clock.judge(t + 1000, 1, now + 200), V::Older);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(clock.judge(42 + k, 7, now + 50000 + k), V::Pending);
  EXPECT_EQ(clock.judge(t + 1000, 1, now + 100200), V::Older);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(clock.judge(45 + k, 7, now + 150000 + k), V::Pending);
  EXPECT_EQ(clock.judge(t + 1000, 1, now + 200200), V::Resync) << "its repeats take the track back";
}

TEST(RunClock, ForgedRunStatesBetweenALockstepRobotsRepeatsNeverTakeOver) {
  // The repeats come 0.1 s apart, longer than the takeover silence: forged states of another run
  // that fit between two repeats must still not take over.
  RunClock clock(settings());
  std::int64_t t = 0, now = 0;
  ASSERT_EQ(clock.judge(t, 1, now), V::Restart);
  for (int k = 0; k < 199; ++k) ASSERT_EQ(clock.judge(t += 1000, 1, now += 200), V::Continue);
  ASSERT_EQ(clock.judge(t + 5000, 1, now), V::Continue);  // forged: the robot's next state is older now
  const std::int64_t next = t + 1000;
  for (int repeat = 0; repeat < 3; ++repeat) {
    const std::int64_t at = now + 100 + 100000 * repeat;
    EXPECT_NE(clock.judge(next, 1, at), V::Restart);
    for (int j = 0; j < 3; ++j) EXPECT_NE(clock.judge(42 + 3 * repeat + j, 7, at + 1000 + 25000 * j), V::Restart) << repeat << " " << j;
  }
}

TEST(RunClock, AForgedRunCannotBeatARealRestartToTheTrack) {
  RunClock clock(settings());
  ASSERT_EQ(live(clock, 0, 1000000), 1001);
  // Run 1 went silent at 1.000 s; run 2 talks from 1.005 s; a forger's burst of run 7 at 1.0601 s
  // never wins, and only delays run 2 (whose count starts over): stamps cannot tell which is real.
  int restarts_of_7 = 0, followed_at = -1;
  for (int k = 0; k < 400 && followed_at < 0; ++k) {
    const std::int64_t now = 1005000 + 1000 * k;
    const V v = clock.judge(1000 * k, 2, now);
    if (now == 1060000)
      for (int j = 0; j < 3; ++j) restarts_of_7 += clock.judge(5 + j, 7, now + 100 + j) == V::Restart;
    if (v == V::Restart) followed_at = k;
  }
  EXPECT_EQ(restarts_of_7, 0);
  EXPECT_GT(followed_at, 250);
  EXPECT_LE(followed_at, 250 + 56) << "run 2, 250 ms after the burst";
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
  EXPECT_EQ(clock.judge(0, 2, 260000), V::Restart);
}

TEST(RunClock, NoStampOverflows) {
  RunClock clock(settings());
  ASSERT_EQ(clock.judge(INT64_MIN + 1, 1, 0), V::Restart);
  EXPECT_EQ(clock.judge(INT64_MAX, 1, INT64_MAX), V::Continue);
  EXPECT_EQ(clock.judge(INT64_MIN, 1, INT64_MIN), V::Older);
  EXPECT_GE(clock.runMicros(), 0);
}
}  // namespace
