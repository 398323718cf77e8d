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

std::int64_t micros(double seconds) noexcept {
  return seconds > 0 && std::isfinite(seconds) ? static_cast<std::int64_t>(std::min(seconds, 1e9) * 1e6) : 0;
}
}  // namespace

RunClock::RunClock(const RunClockSettings& s) noexcept
    : max_step_(micros(s.max_step)),
      silence_(micros(s.takeover_silence)),
      max_trajectory_step_(micros(s.max_trajectory_step)),
      confirm_(std::max(1, s.confirm_states)) {}

bool RunClock::Streak::extend(std::int64_t utime, std::int64_t run_id, std::int64_t max_step) noexcept {
  const std::int64_t step = stepBetween(last, utime);
  const bool continues = count > 0 && run_id == run && step >= 0 && step <= max_step;
  count = continues ? count + 1 : 1;
  run = run_id;
  last = utime;
  return continues;
}

std::int64_t RunClock::takeDiscarded() noexcept {
  const std::int64_t n = discarded_;
  discarded_ = 0;
  return n;
}

void RunClock::discardCandidate() noexcept {
  discarded_ += candidate_.count;
  candidate_.count = 0;
}

void RunClock::live(std::int64_t now_us) noexcept {
  last_live_ = now_us;
  discardCandidate();
  behind_.count = 0;
}

void RunClock::start(std::int64_t utime, std::int64_t run_id, std::int64_t now_us) noexcept {
  started_ = true;
  run_ = run_id;
  last_ = before_last_ = utime;
  run_micros_ = 0;
  live(now_us);
}

bool RunClock::confirms(std::int64_t utime, std::int64_t run_id, std::int64_t now_us) noexcept {
  const int before = candidate_.count;
  if (!candidate_.extend(utime, run_id, max_step_)) discarded_ += before;
  return candidate_.count >= confirm_ && stepBetween(last_live_, now_us) >= silence_;
}

RunClock::Verdict RunClock::judge(std::int64_t utime, std::int64_t run_id, std::int64_t now_us) noexcept {
  if (!started_) {
    start(utime, run_id, now_us);
    return Verdict::Restart;
  }
  if (run_id != run_) {
    if (!confirms(utime, run_id, now_us)) return Verdict::Pending;
    candidate_.count = 0;
    start(utime, run_id, now_us);
    return Verdict::Restart;
  }
  const std::int64_t step = stepBetween(last_, utime);
  if (step == 0) {
    live(now_us);
    return Verdict::Repeat;
  }
  if (step > 0 && step <= max_step_) {
    live(now_us);
    const std::int64_t advance = std::min(step, max_trajectory_step_);
    run_micros_ = run_micros_ > INT64_MAX - advance ? INT64_MAX : run_micros_ + advance;
    before_last_ = last_;
    last_ = utime;
    return Verdict::Continue;
  }
  if (step < 0) {
    // Older. After the state before the last accepted one, and confirmed: the last step was
    // the wrong one, and the stream goes on from here.
    if (utime <= before_last_) return Verdict::Older;
    behind_.extend(utime, run_id, max_step_);
    if (behind_.count < confirm_) return Verdict::Older;
    last_ = utime;
    live(now_us);
    return Verdict::Rewind;
  }
  if (!confirms(utime, run_id, now_us)) return Verdict::Pending;
  candidate_.count = 0;
  before_last_ = last_;
  last_ = utime;  // a paused robot resumed: the trajectory clock goes on from where it was
  live(now_us);
  return Verdict::Jump;
}

}  // namespace gravcomp::control
