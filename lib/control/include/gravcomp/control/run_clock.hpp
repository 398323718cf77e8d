#pragma once
// Which joint states to answer, judged by their stamps and run ids alone. A robot draws a run id
// when it starts and stamps its states on its own clock; within a run that clock only goes
// forward, in steps no longer than `max_step`. Anything else is a wrong, late, replayed or forged
// message until the stream itself proves otherwise:
//  * an older state of the current run is rejected (late or replayed);
//  * a state with the current stamp again is a repeat (a lockstep robot asking again);
//  * a new run id, or a step forward longer than `max_step`, becomes the run's new reality only
//    after `confirm_states` consecutive such states that continue one another, with no state of
//    the current run in between (a restarted robot, or one that paused). Until then they are
//    pending, unanswered; a candidate interrupted by the current run is discarded and counted.
// The very first state is accepted at once. The trajectory clock advances only by accepted
// steps, so no stamp can make a target jump.

#include <cstdint>

namespace gravcomp::control {

class RunClock {
 public:
  enum class Verdict { Continue, Restart, Jump, Repeat, Older, Pending };

  RunClock(double max_step_seconds, int confirm_states) noexcept;
  Verdict judge(std::int64_t utime, std::int64_t run_id) noexcept;

  /// Microseconds of the current run on the trajectory clock (0 at its first state).
  std::int64_t runMicros() const noexcept { return run_micros_; }
  std::int64_t lastUtime() const noexcept { return last_; }
  bool started() const noexcept { return started_; }
  /// Candidate states discarded since the last call (each was counted as a time rejection).
  std::int64_t takeDiscarded() noexcept;

 private:
  bool confirms(std::int64_t utime, std::int64_t run_id) noexcept;
  void discardCandidate() noexcept;

  std::int64_t max_step_;
  int confirm_;
  bool started_ = false;
  std::int64_t run_ = 0, last_ = 0, run_micros_ = 0;
  int candidates_ = 0;
  std::int64_t candidate_run_ = 0, candidate_last_ = 0, discarded_ = 0;
};

}  // namespace gravcomp::control
