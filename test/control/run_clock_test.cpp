// RunClock: which states a controller answers, by their stamps and run ids alone.
#include <cstdint>

#include <gtest/gtest.h>

#include "gravcomp/control/run_clock.hpp"

namespace {
using gravcomp::control::RunClock;
using V = RunClock::Verdict;

TEST(RunClock, TheFirstStateStartsARunAndTheClockGoesForward) {
  RunClock clock(0.25, 3);
  EXPECT_EQ(clock.judge(5000, 1), V::Restart);
  EXPECT_EQ(clock.runMicros(), 0);
  EXPECT_EQ(clock.judge(6000, 1), V::Continue);
  EXPECT_EQ(clock.judge(6000, 1), V::Repeat);
  EXPECT_EQ(clock.judge(5500, 1), V::Older);
  EXPECT_EQ(clock.judge(256000, 1), V::Continue);  // exactly the longest step
  EXPECT_EQ(clock.runMicros(), 251000);
  EXPECT_EQ(clock.takeDiscarded(), 0);
}

TEST(RunClock, ANewRunIdNeedsConsecutiveStatesThatContinueEachOther) {
  RunClock clock(0.25, 3);
  ASSERT_EQ(clock.judge(1000000, 1), V::Restart);
  EXPECT_EQ(clock.judge(0, 2), V::Pending);
  EXPECT_EQ(clock.judge(0, 2), V::Pending);  // a lockstep robot saying its first state again
  EXPECT_EQ(clock.judge(1000, 2), V::Restart);
  EXPECT_EQ(clock.runMicros(), 0);
  EXPECT_EQ(clock.judge(2000, 2), V::Continue);
  EXPECT_EQ(clock.judge(1001000, 1), V::Pending) << "the old run does not come back by itself";
  EXPECT_EQ(clock.judge(3000, 2), V::Continue);
  EXPECT_EQ(clock.takeDiscarded(), 1);
}

TEST(RunClock, CandidatesThatDoNotContinueEachOtherStartOver) {
  RunClock clock(0.25, 2);
  ASSERT_EQ(clock.judge(0, 1), V::Restart);
  EXPECT_EQ(clock.judge(100, 2), V::Pending);
  EXPECT_EQ(clock.judge(100, 3), V::Pending);      // another run id: starts over
  EXPECT_EQ(clock.judge(50, 3), V::Pending);       // goes back: starts over
  EXPECT_EQ(clock.judge(10000000, 3), V::Pending); // too long a step: starts over
  EXPECT_EQ(clock.takeDiscarded(), 3);
  EXPECT_EQ(clock.judge(10001000, 3), V::Restart);
}

TEST(RunClock, ALongStepIsAJumpOnlyOnceConfirmedAndTheRunTimeDoesNotJump) {
  RunClock clock(0.25, 3);
  ASSERT_EQ(clock.judge(0, 1), V::Restart);
  ASSERT_EQ(clock.judge(1000, 1), V::Continue);
  EXPECT_EQ(clock.judge(INT64_MAX, 1), V::Pending);
  EXPECT_EQ(clock.judge(2000, 1), V::Continue);
  EXPECT_EQ(clock.takeDiscarded(), 1);
  EXPECT_EQ(clock.judge(INT64_MIN, 1), V::Older);
  EXPECT_EQ(clock.judge(9002000, 1), V::Pending);
  EXPECT_EQ(clock.judge(9003000, 1), V::Pending);
  EXPECT_EQ(clock.judge(9004000, 1), V::Jump);
  EXPECT_EQ(clock.runMicros(), 2000) << "the trajectory goes on from where it was";
  EXPECT_EQ(clock.judge(9005000, 1), V::Continue);
  EXPECT_EQ(clock.runMicros(), 3000);
}

TEST(RunClock, ConfirmingWithOneStateAcceptsEveryRestartAtOnce) {
  RunClock clock(0.25, 1);
  ASSERT_EQ(clock.judge(0, 1), V::Restart);
  EXPECT_EQ(clock.judge(0, 2), V::Restart);
  EXPECT_EQ(clock.judge(7000000, 2), V::Jump);
}
}  // namespace
