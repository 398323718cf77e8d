#pragma once
// Which joint states to answer, judged by their stamps, their run ids and when they arrive on the
// controller's own monotonic clock. A robot draws a run id when it starts and stamps its states
// on its own clock. The clock follows one track — the run id and stamp of the last state it
// accepted — and a state continues it when it has that run id and steps forward by no more than
// `step_slack` + `rate_tolerance` x (controller time since the track last moved): a robot's clock
// may run faster than the controller's (a lockstep simulation), but not without bound.
//  * The same stamp again is a repeat (a lockstep robot asking again), answered as before.
//  * Anything else — older, too far ahead, another run id — is a challenger (those of the track's
//    run id and those of others are kept apart, so neither kind can interrupt the other).
//    `confirm_states` challengers in a row that continue one another (each by the same rule; a
//    copy counts only `repeat_spacing` after the one before, as a lockstep robot repeats itself),
//    with no state continuing the track in between, become the track: the same run id resynchronizes (a forged
//    or replayed state cannot lock the robot out for more than that many states), another run id
//    is a restart and needs more: no state of the track's run id in any form (continuing, older,
//    repeated) for `takeover_silence`, and challengers spanning that long themselves (a burst of
//    forgeries cannot take over a robot that is still talking, nor beat a restarted one to it).
//  * Challengers are not answered. Older states of the track's run are counted as time rejections
//    at once; other challengers when they are discarded (interrupted by the track).
// The first state starts the track at once. The trajectory clock advances only when the track
// does, by at most `max_trajectory_step` a state, so no stamp can make a target jump.

#include <cstdint>

namespace gravcomp::control {

struct RunClockSettings {
  int confirm_states = 3;
  double step_slack = 0.005;          ///< s: a step this short always continues the track
  double rate_tolerance = 20.0;       ///< how much faster than the controller's the robot's clock may run
  double repeat_spacing = 0.05;       ///< s: copies of one state closer than this are one piece of evidence
  /// s, controller clock: longer than the interval at which a robot waiting for an answer repeats
  /// its state (gravcomp-plant: 0.1 s), or forgeries could fit between two repeats.
  double takeover_silence = 0.25;
  double max_trajectory_step = 0.05;  ///< s: the most the trajectory clock moves in one state
};

class RunClock {
 public:
  /// What a state's arrival means for the track.
  enum class Arrival { Continue, Restart, Resync, Repeat, Older, Pending };
  using Verdict [[deprecated("use Arrival")]] = Arrival;

  /// The settings must be valid (positive, finite; the Controller checks them).
  explicit RunClock(const RunClockSettings& settings) noexcept;
  /// utime: the state's stamp; now_us: the controller's monotonic clock when it arrived.
  Arrival judge(std::int64_t utime, std::int64_t run_id, std::int64_t now_us) noexcept;

  /// Microseconds of the current run on the trajectory clock (0 at its first state).
  std::int64_t runMicros() const noexcept { return run_micros_; }
  std::int64_t lastUtime() const noexcept { return track_.last; }
  bool started() const noexcept { return started_; }
  /// Challengers discarded since the last call that were not counted on arrival.
  std::int64_t takeDiscarded() noexcept;

 private:
  struct Track {
    std::int64_t run = 0, last = 0, last_now = 0;
    std::int64_t heard = 0;        // the track: when a state of its run id last arrived, in any form
    std::int64_t first_now = 0;    // challengers: when the first arrived
    int count = 0, uncounted = 0;  // challengers: states so far, and those not yet counted
  };
  bool continues(const Track& t, std::int64_t utime, std::int64_t now_us) const noexcept;
  bool challenge(Track& c, std::int64_t utime, std::int64_t run_id, std::int64_t now_us, bool counted) noexcept;
  void discard(Track& challenger) noexcept;

  int confirm_;
  std::int64_t slack_, spacing_, silence_, max_trajectory_step_;
  double rate_;
  bool started_ = false;
  Track track_, resync_, restart_;  // the track, and challengers of its run id and of others
  std::int64_t run_micros_ = 0, discarded_ = 0;
};

}  // namespace gravcomp::control
