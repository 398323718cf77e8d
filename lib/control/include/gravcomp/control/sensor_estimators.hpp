#pragma once
// What the controller believes about gravity and the base's rotation, from accelerometer and gyro
// readings, with the safeguards a robot needs:
//  * no accelerometer reading yet -> level gravity, flagged (as the thesis does);
//  * a reading older than `stale_after` -> the last good value, then a linear ramp to level
//    gravity over `ramp_time`, flagged;
//  * a non-finite reading, one beyond the sensor's range, one stamped more than `max_lead`
//    ahead of the newest joint state (its age could never be judged, and it would shut out the
//    readings after it) or one older than the last accepted reading (late or replayed) ->
//    rejected, counted, never applied;
//  * an optional first-order low-pass on the specific force: cutoff fc, so a latency (group delay
//    at low frequencies) of 1 / (2 pi fc) — 16 ms at 10 Hz.
//
// Two sides, each for one thread: offer() for the thread that receives readings (it checks,
// counts and filters every reading, then hands the result over without a lock), and at(),
// reset() and noteState() for the control thread. Used from one thread, both sides work the same.
// Times are microsecond stamps on the robot's clock. Nothing here allocates, throws or locks.

#include <atomic>
#include <cstdint>

#include <Eigen/Core>

#include "gravcomp/control/flags.hpp"
#include "gravcomp/control/latest_value.hpp"
#include "gravcomp/types.hpp"

namespace gravcomp::control {

struct AccelerometerConfig {
  Eigen::Matrix3d rotation_base_sensor = Eigen::Matrix3d::Identity();  ///< R_BS
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, sensor in the base frame (exact term)
  double range = 2.0 * kStandardGravity;  ///< m/s^2 per axis: readings at or beyond are rejected (BMA180 at +-2 g)
  double stale_after = 0.1;               ///< s
  double max_lead = 0.01;                 ///< s a reading may be stamped ahead of the newest joint state
  double ramp_time = 1.0;                 ///< s, from the last good reading to level gravity
  double level_gravity = kStandardGravity;  ///< m/s^2
  double lowpass_hz = 0.0;                ///< cutoff; 0 = no filter
};

struct GyroConfig {
  Eigen::Matrix3d rotation_base_sensor = Eigen::Matrix3d::Identity();
  double stale_after = 0.1;  ///< s: older readings count as no rotation information
  double max_lead = 0.01;    ///< s a reading may be stamped ahead of the newest joint state
  double range = 35.0;       ///< rad/s per axis (2000 deg/s, a common full scale): beyond is rejected
  /// rad/s^2: the finite-difference derivative is clipped to this norm (a noisy or hostile pair
  /// of readings 1 ms apart would otherwise imply any acceleration at all).
  double max_angular_acceleration = 500.0;
};

/// What offer() did with a reading: a refusal has the name of its Rejection.
enum class [[nodiscard]] ReadingVerdict {
  Accepted,
  NonFiniteInput,  ///< a NaN or infinity
  OutOfRange,      ///< at or beyond the sensor's range
  BadTime,         ///< stamped too far ahead of the joint states, or older than the last accepted reading
  NonFinite [[deprecated("use NonFiniteInput")]] = NonFiniteInput,
};
using Verdict [[deprecated("use ReadingVerdict")]] = ReadingVerdict;

namespace detail {
// The stamp rules and the hand-off shared by both estimators. Receiving side: admit() a stamp
// (not more than max_lead ahead of the newest joint state; not older than the last accepted
// reading, unless that one was itself too far ahead to be right), then publish() what it
// produced. Control side: newest() takes what was published, reset() makes the receiving side
// forget (an epoch it sees on its next reading).
template <typename Snapshot>  // a struct with std::uint32_t epoch and std::int64_t utime
class ReadingHandoff {
 public:
  static constexpr std::int64_t kNone = INT64_MIN;

  /// Receiving side: false when `utime` must be rejected; `forgot` says a reset was asked for.
  bool admit(std::int64_t utime, double max_lead, bool& forgot) noexcept {
    const std::uint32_t epoch = epoch_.load(std::memory_order_acquire);
    forgot = epoch != producer_epoch_;
    if (forgot) {
      producer_epoch_ = epoch;
      last_ = kNone;
    }
    const std::int64_t newest = newest_state_.load(std::memory_order_acquire);
    if (newest != kNone && secondsAhead(utime, newest) > max_lead) return false;
    if (last_ == kNone || utime >= last_) return true;
    return newest != kNone && secondsAhead(last_, newest) > max_lead;  // the last one was not right either
  }
  void publish(Snapshot snapshot) noexcept {
    snapshot.epoch = producer_epoch_;
    last_ = snapshot.utime;
    handoff_.publish(snapshot);
  }

  /// Control side: the newest reading of the current epoch, or null; a reading stamped more than
  /// max_lead ahead of `now_utime` (accepted before any joint state said what time it is) is not
  /// used, and the next good reading replaces it.
  const Snapshot* newest(std::int64_t now_utime, double max_lead) noexcept {
    if (handoff_.take(latest_)) have_latest_ = true;
    if (have_latest_ && latest_.epoch != epoch_.load(std::memory_order_acquire)) have_latest_ = false;
    if (!have_latest_ || secondsAhead(latest_.utime, now_utime) > max_lead) return nullptr;
    return &latest_;
  }
  void reset() noexcept {
    epoch_.fetch_add(1, std::memory_order_acq_rel);
    have_latest_ = false;
  }
  void noteState(std::int64_t utime) noexcept { newest_state_.store(utime, std::memory_order_release); }

 private:
  std::atomic<std::uint32_t> epoch_{0};
  std::atomic<std::int64_t> newest_state_{kNone};
  LatestValue<Snapshot> handoff_;
  static double secondsAhead(std::int64_t a, std::int64_t b) noexcept {
    return (static_cast<double>(a) - static_cast<double>(b)) * 1e-6;
  }

  std::uint32_t producer_epoch_ = 0;  // receiving side
  std::int64_t last_ = kNone;         // receiving side
  Snapshot latest_{};                 // control side
  bool have_latest_ = false;          // control side
};
}  // namespace detail

class GravityEstimator {
 public:
  /// Rejections are counted in `log` (may be null: not counted).
  explicit GravityEstimator(const AccelerometerConfig& config = {}, RejectionLog* log = nullptr) : config_(config), log_(log) {}

  /// Receiving side: a specific-force reading in the sensor frame (m/s^2).
  ReadingVerdict offer(std::int64_t utime, const Eigen::Vector3d& specific_force) noexcept;

  struct Estimate {
    Eigen::Vector3d gravity = Eigen::Vector3d::Zero();  ///< apparent gravity in the base frame, m/s^2
    double age = -1.0;   ///< s since the last good reading; -1 when there was none
    bool none = true, stale = false, ramping = false;
  };
  /// Control side: the estimate at `now_utime` (the joint state's stamp).
  Estimate at(std::int64_t now_utime) noexcept;
  /// Control side: forget every reading (a restarted robot).
  void reset() noexcept { handoff_.reset(); }
  /// Control side: the newest accepted joint state's stamp, against which readings are judged.
  void noteState(std::int64_t utime) noexcept { handoff_.noteState(utime); }
  const AccelerometerConfig& config() const noexcept { return config_; }

 private:
  struct Snapshot {
    std::uint32_t epoch = 0;
    std::int64_t utime = 0;
    Eigen::Vector3d specific_force_base = Eigen::Vector3d::Zero();  // filtered
  };

  AccelerometerConfig config_;
  RejectionLog* log_;
  detail::ReadingHandoff<Snapshot> handoff_;
  Snapshot last_;       // receiving side: the last accepted reading, filtered
  bool have_ = false;   // receiving side
};

/// Angular rate from the gyro, and its derivative by finite differences of successive readings.
class GyroEstimator {
 public:
  explicit GyroEstimator(const GyroConfig& config = {}, RejectionLog* log = nullptr) : config_(config), log_(log) {}
  /// Receiving side: an angular-rate reading in the sensor frame (rad/s).
  ReadingVerdict offer(std::int64_t utime, const Eigen::Vector3d& angular_velocity) noexcept;

  struct Estimate {
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      ///< rad/s, base frame
    Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< rad/s^2, base frame
    bool valid = false;  ///< false: none yet or stale; both are then zero
  };
  Estimate at(std::int64_t now_utime) noexcept;
  void reset() noexcept { handoff_.reset(); }
  void noteState(std::int64_t utime) noexcept { handoff_.noteState(utime); }

 private:
  struct Snapshot {
    std::uint32_t epoch = 0;
    std::int64_t utime = 0;
    Eigen::Vector3d rate = Eigen::Vector3d::Zero(), acceleration = Eigen::Vector3d::Zero();
  };

  GyroConfig config_;
  RejectionLog* log_;
  detail::ReadingHandoff<Snapshot> handoff_;
  Snapshot last_;          // receiving side
  bool have_ = false;      // receiving side
};

}  // namespace gravcomp::control
