#include "gravcomp/control/flags.hpp"

#include <cstddef>

namespace gravcomp::control {
namespace {
// Indexed by Rejection.
constexpr std::uint32_t kFlagOf[] = {flag::kNonFiniteInput, flag::kOutOfRange, flag::kSizeMismatch, flag::kBadTime, flag::kBeyondLimits};
constexpr std::size_t slotOf(Rejection why) noexcept { return static_cast<std::size_t>(why); }
}  // namespace

void RejectionLog::count(Rejection why, std::int64_t times) noexcept {
  if (times <= 0) return;
  const std::size_t k = slotOf(why);
  counts_[k].fetch_add(times, std::memory_order_relaxed);
  pending_.fetch_or(kFlagOf[k], std::memory_order_acq_rel);
}

Counters RejectionLog::totals() const noexcept {
  Counters c;
  c.non_finite_input = counts_[slotOf(Rejection::NonFiniteInput)].load(std::memory_order_relaxed);
  c.out_of_range = counts_[slotOf(Rejection::OutOfRange)].load(std::memory_order_relaxed);
  c.size_mismatch = counts_[slotOf(Rejection::SizeMismatch)].load(std::memory_order_relaxed);
  c.bad_time = counts_[slotOf(Rejection::BadTime)].load(std::memory_order_relaxed);
  c.beyond_limits = counts_[slotOf(Rejection::BeyondLimits)].load(std::memory_order_relaxed);
  return c;
}

}  // namespace gravcomp::control
