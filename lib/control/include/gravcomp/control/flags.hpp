#pragma once
// What a tick reports besides its torques: flag bits for this tick and rejection counters since
// start. Rejections are counted where they happen — in the thread that receives a message — so
// the counters are atomic; a burst of bad messages counts every one.

#include <atomic>
#include <cstdint>

namespace gravcomp::control {

/// Flag bits; the values are those of the status message's FLAG_* constants.
namespace flag {
inline constexpr std::uint32_t kNoSensor = 1;         ///< no accelerometer reading yet: level gravity used
inline constexpr std::uint32_t kSensorStale = 2;      ///< the last good reading is older than stale_after
inline constexpr std::uint32_t kGravityRamp = 4;      ///< ramping from the last good reading to level gravity
inline constexpr std::uint32_t kRejectedNan = 8;      ///< a non-finite reading or state was rejected since the last tick
inline constexpr std::uint32_t kRejectedRange = 16;   ///< a reading beyond the sensor's range was rejected
inline constexpr std::uint32_t kRejectedSize = 32;    ///< a state with the wrong joint count, or an undecodable message
inline constexpr std::uint32_t kPlantGap = 64;        ///< no joint state for longer than the gap limit
inline constexpr std::uint32_t kNoGyro = 128;         ///< no gyro reading (or a stale one): the exact term assumes no rotation
inline constexpr std::uint32_t kSaturated = 256;      ///< the commanded torque was clipped to the limits
inline constexpr std::uint32_t kIkLimited = 512;      ///< the Cartesian target was not reachable exactly
inline constexpr std::uint32_t kRejectedTime = 1024;  ///< a reading or state with a stamp that cannot be right was rejected
inline constexpr std::uint32_t kTermFailed = 2048;    ///< a term could not be computed (an overflow): it is zero this tick
inline constexpr std::uint32_t kRejectedLimits = 4096;  ///< a state beyond the joint limits (plus the margin) or too fast
}  // namespace flag

/// Why an input was refused.
enum class Rejection : std::int8_t { NonFinite, OutOfRange, Size, Time, Limits };

/// Rejections since start.
struct Counters {
  std::int64_t rejected_nan = 0;     ///< non-finite sensor readings and joint states
  std::int64_t rejected_range = 0;   ///< sensor readings beyond the sensor's range
  std::int64_t rejected_size = 0;    ///< joint states of the wrong size, and messages that did not decode
  std::int64_t rejected_time = 0;    ///< readings and states whose stamps cannot be right (see Controller)
  std::int64_t rejected_limits = 0;  ///< joint states beyond the joint limits plus the margin, or too fast
};

/// The counters and the flags since the last tick, safe to update from any thread (lock-free).
class RejectionLog {
 public:
  void count(Rejection why, std::int64_t times = 1) noexcept;
  Counters totals() const noexcept;
  /// The rejection flags raised since the last call, cleared.
  std::uint32_t takeFlags() noexcept { return pending_.exchange(0, std::memory_order_acq_rel); }

 private:
  std::atomic<std::int64_t> counts_[5] = {};
  std::atomic<std::uint32_t> pending_{0};
};

}  // namespace gravcomp::control
