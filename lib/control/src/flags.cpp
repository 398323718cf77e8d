#include "gravcomp/control/flags.hpp"

namespace gravcomp::control {
namespace {
constexpr std::uint32_t kFlagOf[] = {flag::kRejectedNan, flag::kRejectedRange, flag::kRejectedSize, flag::kRejectedTime,
                                     flag::kRejectedLimits};
}  // namespace

void RejectionLog::count(Rejection why, std::int64_t times) noexcept {
  if (times <= 0) return;
  const auto k = static_cast<std::size_t>(why);
  counts_[k].fetch_add(times, std::memory_order_relaxed);
  pending_.fetch_or(kFlagOf[k], std::memory_order_acq_rel);
}

Counters RejectionLog::totals() const noexcept {
  Counters c;
  c.rejected_nan = counts_[0].load(std::memory_order_relaxed);
  c.rejected_range = counts_[1].load(std::memory_order_relaxed);
  c.rejected_size = counts_[2].load(std::memory_order_relaxed);
  c.rejected_time = counts_[3].load(std::memory_order_relaxed);
  c.rejected_limits = counts_[4].load(std::memory_order_relaxed);
  return c;
}

}  // namespace gravcomp::control
