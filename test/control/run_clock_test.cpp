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
  return s;  // 0.25 s steps, 50 ms silence, 50 ms trajectory steps
}

TEST(RunClock, TheFirstStateStartsARunAndTheClockGoesForward) {
  RunClock clock(settings());
  EXPECT_EQ(clock.judge(5000, 1, 0), V::Restart);
  EXPECT_EQ(clock.runMicros(), 0);
  EXPECT_EQ(clock.judge(6000, 1, 1000), V::Continue);
  EXPECT_EQ(clock.judge(6000, 1, 1100), V::Repeat);
  EXPECT_EQ(clock.judge(5500, 1, 1200), V::Older);
  EXPECT_EQ(clock.judge(256000, 1, 2000), V::Continue);  // exactly the longest step
  EXPECT_EQ(clock.runMicros(), 1000 + 50000) << "the trajectory moves at most 50 ms a state";
  EXPECT_EQ(clock.takeDiscarded(), 0);
}

TEST(RunClock, ANewRunIdNeedsConsecutiveStatesAndASilentCurrentRun) {
  RunClock clock(settings());
  ASSERT_EQ(clock.judge(1000000, 1, 0), V::Restart);
  EXPECT_EQ(clock.judge(0, 2, 60000), V::Pending);
  EXPECT_EQ(clock.judge(0, 2, 160000), V::Pending);  // a lockstep robot saying its first state again
  EXPECT_EQ(clock.judge(0, 2, 260000), V::Restart);
  EXPECT_EQ(clock.runMicros(), 0);
  EXPECT_EQ(clock.judge(2000, 2, 261000), V::Continue);
  EXPECT_EQ(clock.judge(1001000, 1, 262000), V::Pending) << "the old run does not come back by itself";
  EXPECT_EQ(clock.judge(3000, 2, 263000), V::Continue);
  EXPECT_EQ(clock.takeDiscarded(), 1);
}

TEST(RunClock, CopiesInABurstCannotTakeOverALiveRun) {
  RunClock clock(settings());
  ASSERT_EQ(clock.judge(0, 1, 0), V::Restart);
  ASSERT_EQ(clock.judge(1000, 1, 1000), V::Continue);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(clock.judge(INT64_MAX, 1, 1100 + k), V::Pending);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(clock.judge(5, 777, 1300 + k), V::Pending);
  EXPECT_EQ(clock.judge(2000, 1, 2000), V::Continue);
  EXPECT_EQ(clock.takeDiscarded(), 200);
  // The same burst once the run has been silent for 50 ms is a restart (the robot is gone).
  for (int k = 0; k < 2; ++k) EXPECT_EQ(clock.judge(5, 777, 52000 + k), V::Pending);
  EXPECT_EQ(clock.judge(5, 777, 52002), V::Restart);
}

TEST(RunClock, CandidatesThatDoNotContinueEachOtherStartOver) {
  RunClock clock(settings(2));
  ASSERT_EQ(clock.judge(0, 1, 0), V::Restart);
  EXPECT_EQ(clock.judge(100, 2, 100000), V::Pending);
  EXPECT_EQ(clock.judge(100, 3, 100001), V::Pending);       // another run id: starts over
  EXPECT_EQ(clock.judge(50, 3, 100002), V::Pending);        // goes back: starts over
  EXPECT_EQ(clock.judge(10000000, 3, 100003), V::Pending);  // too long a step: starts over
  EXPECT_EQ(clock.takeDiscarded(), 3);
  EXPECT_EQ(clock.judge(10001000, 3, 100004), V::Restart);
}

TEST(RunClock, ALongStepIsAJumpOnlyOnceConfirmedAndTheRunTimeDoesNotJump) {
  RunClock clock(settings());
  ASSERT_EQ(clock.judge(0, 1, 0), V::Restart);
  ASSERT_EQ(clock.judge(1000, 1, 1000), V::Continue);
  EXPECT_EQ(clock.judge(INT64_MAX, 1, 1500), V::Pending);
  EXPECT_EQ(clock.judge(2000, 1, 2000), V::Continue);
  EXPECT_EQ(clock.takeDiscarded(), 1);
  EXPECT_EQ(clock.judge(INT64_MIN, 1, 2500), V::Older);
  // Paused for 9 s, then back: three states confirm it.
  EXPECT_EQ(clock.judge(9002000, 1, 9002000), V::Pending);
  EXPECT_EQ(clock.judge(9003000, 1, 9003000), V::Pending);
  EXPECT_EQ(clock.judge(9004000, 1, 9004000), V::Jump);
  EXPECT_EQ(clock.runMicros(), 2000) << "the trajectory goes on from where it was";
  EXPECT_EQ(clock.judge(9005000, 1, 9005000), V::Continue);
  EXPECT_EQ(clock.runMicros(), 3000);
}

TEST(RunClock, AForgedStepIsUndoneByTheLiveStatesThatFollowIt) {
  RunClock clock(settings());
  ASSERT_EQ(clock.judge(0, 1, 0), V::Restart);
  ASSERT_EQ(clock.judge(1000, 1, 1000), V::Continue);
  ASSERT_EQ(clock.judge(250000, 1, 1500), V::Continue);  // forged, but in the window
  EXPECT_EQ(clock.judge(2000, 1, 2000), V::Older);
  EXPECT_EQ(clock.judge(3000, 1, 3000), V::Older);
  EXPECT_EQ(clock.judge(4000, 1, 4000), V::Rewind);
  EXPECT_EQ(clock.judge(5000, 1, 5000), V::Continue);
  // Replays from before the state ahead of the suspicious step never rewind.
  ASSERT_EQ(clock.judge(6000, 1, 6000), V::Continue);
  for (int k = 0; k < 10; ++k) EXPECT_EQ(clock.judge(100 + k, 1, 6100 + k), V::Older);
  EXPECT_EQ(clock.judge(7000, 1, 7000), V::Continue);
}

TEST(RunClock, ConfirmingWithOneStateAcceptsEveryRestartOnceSilent) {
  RunClock clock(settings(1));
  ASSERT_EQ(clock.judge(0, 1, 0), V::Restart);
  EXPECT_EQ(clock.judge(0, 2, 10000), V::Pending) << "the current run spoke 10 ms ago";
  EXPECT_EQ(clock.judge(0, 2, 60000), V::Restart);
  EXPECT_EQ(clock.judge(7000000, 2, 120000), V::Jump);
}

TEST(RunClock, NoStampOverflows) {
  RunClockSettings s = settings();
  s.max_step = 1e6;
  s.max_trajectory_step = 1e6;
  RunClock clock(s);
  ASSERT_EQ(clock.judge(INT64_MIN + 1, 1, 0), V::Restart);
  std::int64_t t = INT64_MIN + 1;
  for (int k = 0; k < 20000 && t < INT64_MAX - 1000000000000; ++k) {
    t += 900000000000;
    ASSERT_EQ(clock.judge(t, 1, k), V::Continue);
  }
  EXPECT_GE(clock.runMicros(), 0);
}
}  // namespace
