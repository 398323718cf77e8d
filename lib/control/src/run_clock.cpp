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
    : confirm_(std::max(1, s.confirm_states)),
      slack_(micros(s.step_slack)),
      spacing_(micros(s.repeat_spacing)),
      silence_(micros(s.takeover_silence)),
      max_trajectory_step_(micros(s.max_trajectory_step)),
      rate_(std::isfinite(s.rate_tolerance) && s.rate_tolerance > 0 ? std::min(s.rate_tolerance, 1e6) : 1.0) {}

std::int64_t RunClock::takeDiscarded() noexcept {
  const std::int64_t n = discarded_;
  discarded_ = 0;
  return n;
}

void RunClock::discard(Track& challenger) noexcept {
  discarded_ += challenger.uncounted;
  challenger = Track{};
}

// Forward by at most the slack plus what the controller's clock allows since the track moved.
bool RunClock::continues(const Track& t, std::int64_t utime, std::int64_t now_us) const noexcept {
  const std::int64_t step = stepBetween(t.last, utime);
  if (step <= 0) return false;
  const double elapsed = std::max(0.0, static_cast<double>(stepBetween(t.last_now, now_us)));
  return static_cast<double>(step) <= static_cast<double>(slack_) + rate_ * elapsed;
}

// Adds a challenger; true when the challengers now confirm one another.
bool RunClock::challenge(Track& c, std::int64_t utime, std::int64_t run_id, std::int64_t now_us, bool counted) noexcept {
  const bool same_stream = c.count > 0 && run_id == c.run;
  if (same_stream && utime == c.last) {
    // A copy: evidence only when it comes as a robot repeating itself would, not in a burst.
    if (stepBetween(c.last_now, now_us) < spacing_) {
      if (!counted) ++c.uncounted;
      return false;
    }
  } else if (!same_stream || !continues(c, utime, now_us)) {
    discard(c);
    c.run = run_id;
    c.first_now = now_us;
  }
  c.last = utime;
  c.last_now = now_us;
  c.count = std::min(c.count + 1, confirm_);
  if (!counted) ++c.uncounted;
  return c.count >= confirm_;
}

RunClock::Arrival RunClock::judge(std::int64_t utime, std::int64_t run_id, std::int64_t now_us) noexcept {
  if (!started_) {
    started_ = true;
    track_ = Track{run_id, utime, now_us, now_us};
    run_micros_ = 0;
    return Arrival::Restart;
  }
  if (run_id == track_.run) {
    // Any state of the track's run, even one not followed (a lockstep robot repeating itself), is
    // that run talking: no other run may take over across it.
    track_.heard = now_us;
    discard(restart_);
    if (utime == track_.last) return Arrival::Repeat;
    if (continues(track_, utime, now_us)) {
      const std::int64_t advance = std::min(stepBetween(track_.last, utime), max_trajectory_step_);
      run_micros_ = run_micros_ > INT64_MAX - advance ? INT64_MAX : run_micros_ + advance;
      track_.last = utime;
      track_.last_now = now_us;
      discard(resync_);
      discard(restart_);
      return Arrival::Continue;
    }
  }
  const bool older = run_id == track_.run && utime < track_.last;
  const bool restart = run_id != track_.run;
  Track& challenger = restart ? restart_ : resync_;
  const bool confirmed = challenge(challenger, utime, run_id, now_us, older);
  const bool may_restart = stepBetween(track_.heard, now_us) >= silence_ &&
                           (confirm_ == 1 || stepBetween(challenger.first_now, now_us) >= silence_);
  if (confirmed && (!restart || may_restart)) {
    challenger = Track{};  // it is the track now: nothing of it was wrong
    if (restart) discard(resync_);  // those were of the run that ended
    track_ = Track{run_id, utime, now_us, now_us};
    if (restart) run_micros_ = 0;
    return restart ? Arrival::Restart : Arrival::Resync;
  }
  return older ? Arrival::Older : Arrival::Pending;
}

}  // namespace gravcomp::control
