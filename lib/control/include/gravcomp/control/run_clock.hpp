#pragma once
// Which joint states to answer, judged by their stamps, their run ids and when they arrive. A
// robot draws a run id when it starts and stamps its states on its own clock; within a run that
// clock goes forward in steps no longer than `max_step`. Anything else is a wrong, late, replayed
// or forged message until the stream itself proves otherwise:
//  * the same stamp again is a repeat (a lockstep robot asking again);
//  * an older state is rejected (late or replayed) — unless `confirm_states` of them in a row
//    continue one another from after the state before the last accepted one: then that last
//    step was the forgery, and the clock rewinds to them (one forged step locks no one out);
//  * a new run id, or a step forward longer than `max_step`, is followed only after
//    `confirm_states` consecutive states that continue one another AND once the current run has
//    been silent for `takeover_silence` on the controller's own clock (a restarted or paused
//    robot); until then such states are pending, unanswered, and an interrupted candidate is
//    discarded and counted. A burst of copies cannot take over a live robot.
// The very first state is accepted at once. The trajectory clock advances only by accepted steps,
// each at most `max_trajectory_step`, so no stamp can make a target jump.

#include <cstdint>

namespace gravcomp::control {

struct RunClockSettings {
  double max_step = 0.25;             ///< s, robot clock
  int confirm_states = 3;
  double takeover_silence = 0.05;     ///< s, controller clock
  double max_trajectory_step = 0.05;  ///< s: the most the trajectory clock moves in one state
};

class RunClock {
 public:
  enum class Verdict { Continue, Restart, Jump, Rewind, Repeat, Older, Pending };

  /// The settings must be valid (positive, finite; the Controller checks them).
  explicit RunClock(const RunClockSettings& settings) noexcept;
  /// utime: the state's stamp; now_us: the controller's monotonic clock when it arrived.
  Verdict judge(std::int64_t utime, std::int64_t run_id, std::int64_t now_us) noexcept;

  /// Microseconds of the current run on the trajectory clock (0 at its first state).
  std::int64_t runMicros() const noexcept { return run_micros_; }
  std::int64_t lastUtime() const noexcept { return last_; }
  bool started() const noexcept { return started_; }
  /// Candidate states discarded since the last call (each was counted as a time rejection).
  std::int64_t takeDiscarded() noexcept;

 private:
  // A run of states that continue one another (same run id, steps of 0 to max_step).
  struct Streak {
    int count = 0;
    std::int64_t run = 0, last = 0;
    bool extend(std::int64_t utime, std::int64_t run_id, std::int64_t max_step) noexcept;  // false: started over
  };
  bool confirms(std::int64_t utime, std::int64_t run_id, std::int64_t now_us) noexcept;
  void discardCandidate() noexcept;
  void live(std::int64_t now_us) noexcept;
  void start(std::int64_t utime, std::int64_t run_id, std::int64_t now_us) noexcept;

  std::int64_t max_step_, silence_, max_trajectory_step_;
  int confirm_;
  bool started_ = false;
  std::int64_t run_ = 0, last_ = 0, before_last_ = 0, run_micros_ = 0, last_live_ = 0;
  Streak candidate_, behind_;
  std::int64_t discarded_ = 0;
};

}  // namespace gravcomp::control
