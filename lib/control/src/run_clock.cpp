#include "gravcomp/control/run_clock.hpp"

#include <algorithm>
#include <cmath>

namespace gravcomp::control {
namespace {
// b - a, saturated instead of overflowing (stamps can be anything a message carries).
std::int64_t stepBetween(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t difference = 0;
  if (__builtin_sub_overflow(b, a, &difference)) return b > a ? INT64_MAX : INT64_MIN;
  return difference;
}
}  // namespace

RunClock::RunClock(double max_step_seconds, int confirm_states) noexcept
    : max_step_(static_cast<std::int64_t>(std::clamp(max_step_seconds, 0.0, 1e9) * 1e6)), confirm_(std::max(1, confirm_states)) {}

std::int64_t RunClock::takeDiscarded() noexcept {
  const std::int64_t n = discarded_;
  discarded_ = 0;
  return n;
}

void RunClock::discardCandidate() noexcept {
  discarded_ += candidates_;
  candidates_ = 0;
}

bool RunClock::confirms(std::int64_t utime, std::int64_t run_id) noexcept {
  const std::int64_t step = stepBetween(candidate_last_, utime);
  if (candidates_ > 0 && run_id == candidate_run_ && step >= 0 && step <= max_step_) {
    ++candidates_;
  } else {
    discardCandidate();
    candidates_ = 1;
    candidate_run_ = run_id;
  }
  candidate_last_ = utime;
  if (candidates_ < confirm_) return false;
  candidates_ = 0;
  return true;
}

RunClock::Verdict RunClock::judge(std::int64_t utime, std::int64_t run_id) noexcept {
  if (started_ && run_id == run_) {
    const std::int64_t step = stepBetween(last_, utime);
    if (step < 0) return Verdict::Older;
    if (step == 0) return Verdict::Repeat;
    if (step <= max_step_) {
      discardCandidate();
      run_micros_ += step;
      last_ = utime;
      return Verdict::Continue;
    }
    if (!confirms(utime, run_id)) return Verdict::Pending;
    last_ = utime;  // a paused robot resumed: the trajectory clock goes on from where it was
    return Verdict::Jump;
  }
  if (started_ && !confirms(utime, run_id)) return Verdict::Pending;
  started_ = true;
  run_ = run_id;
  last_ = utime;
  run_micros_ = 0;
  return Verdict::Restart;
}

}  // namespace gravcomp::control
