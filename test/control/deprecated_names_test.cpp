// The previous release's names of the control vocabulary stay one release, as aliases of the new
// ones: each must mean exactly what its new name means, or old code would change behaviour
// silently. (This file alone uses them, on purpose.)
#include <type_traits>

#include <gtest/gtest.h>

#if defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#endif

#include "gravcomp/control.hpp"

namespace {
using namespace gravcomp::control;

static_assert(flag::kRejectedNan == flag::kNonFiniteInput && flag::kNonFiniteInput == 8);
static_assert(flag::kRejectedRange == flag::kOutOfRange && flag::kOutOfRange == 16);
static_assert(flag::kRejectedSize == flag::kSizeMismatch && flag::kSizeMismatch == 32);
static_assert(flag::kRejectedTime == flag::kBadTime && flag::kBadTime == 1024);
static_assert(flag::kRejectedLimits == flag::kBeyondLimits && flag::kBeyondLimits == 4096);

static_assert(Rejection::NonFinite == Rejection::NonFiniteInput);
static_assert(Rejection::Size == Rejection::SizeMismatch);
static_assert(Rejection::Time == Rejection::BadTime);
static_assert(Rejection::Limits == Rejection::BeyondLimits);

static_assert(TickVerdict::RejectedSize == TickVerdict::SizeMismatch);
static_assert(TickVerdict::RejectedNonFinite == TickVerdict::NonFiniteInput);
static_assert(TickVerdict::RejectedLimits == TickVerdict::BeyondLimits);
static_assert(TickVerdict::RejectedTime == TickVerdict::BadTime);

static_assert(std::is_same_v<Verdict, ReadingVerdict>);
static_assert(Verdict::NonFinite == ReadingVerdict::NonFiniteInput);
static_assert(std::is_same_v<RunClock::Verdict, RunClock::Arrival>);
static_assert(TargetConfig::Kind::Holds == TargetConfig::Kind::HoldSequence);

// Each old Rejection counts where its new name does, and raises the same flag.
TEST(DeprecatedNames, OldRejectionsCountUnderTheirNewNames) {
  RejectionLog log;
  log.count(Rejection::NonFinite, 1);
  log.count(Rejection::OutOfRange, 2);
  log.count(Rejection::Size, 3);
  log.count(Rejection::Time, 4);
  log.count(Rejection::Limits, 5);
  const Counters c = log.totals();
  EXPECT_EQ(c.non_finite_input, 1);
  EXPECT_EQ(c.out_of_range, 2);
  EXPECT_EQ(c.size_mismatch, 3);
  EXPECT_EQ(c.bad_time, 4);
  EXPECT_EQ(c.beyond_limits, 5);
  EXPECT_EQ(log.takeFlags(), 8u | 16u | 32u | 1024u | 4096u);
}

}  // namespace
