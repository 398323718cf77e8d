#pragma once
// What the controller believes about gravity and the base's rotation, from the accelerometer and
// gyro messages, with the safeguards a robot needs:
//  * no accelerometer reading yet -> level gravity, flagged (as the thesis does);
//  * a reading older than `stale_after` -> the last good value, then a linear ramp to level
//    gravity over `ramp_time`, flagged;
//  * a non-finite reading, or one beyond the sensor's range -> rejected, counted, never applied;
//  * an optional first-order low-pass on the specific force: cutoff fc, so a latency (group delay
//    at low frequencies) of 1 / (2 pi fc) — 16 ms at 10 Hz.
// Times are message utimes in microseconds, all on the plant's clock. Nothing here allocates.

#include <cstdint>

#include <Eigen/Core>

#include "gravcomp/types.hpp"

namespace gravcomp::controller {

struct AccelerometerConfig {
  Eigen::Matrix3d rotation_base_sensor = Eigen::Matrix3d::Identity();  ///< R_BS
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, sensor in the base frame (exact term)
  double range = 2.0 * kStandardGravity;         ///< m/s^2 per axis: readings beyond are rejected (BMA180 at +-2 g)
  double stale_after = 0.1;          ///< s
  double ramp_time = 1.0;            ///< s, from the last good reading to level gravity
  double level_gravity = kStandardGravity;       ///< m/s^2
  double lowpass_hz = 0.0;           ///< cutoff; 0 = no filter
};

enum class Verdict { Accepted, NonFinite, OutOfRange };

class GravityEstimator {
 public:
  explicit GravityEstimator(const AccelerometerConfig& config = {}) : config_(config) {}

  /// A new reading (specific force in the sensor frame, m/s^2).
  Verdict offer(std::int64_t utime, const double specific_force[3]) noexcept;

  struct Estimate {
    Eigen::Vector3d gravity;         ///< apparent gravity in the base frame, m/s^2
    double age = -1.0;               ///< s since the last good reading; -1 when there was none
    bool none = true, stale = false, ramping = false;
  };
  Estimate at(std::int64_t now_utime) const noexcept;
  /// Forgets every reading (a plant restarted its clock).
  void reset() noexcept { have_ = false; }

 private:
  AccelerometerConfig config_;
  bool have_ = false;
  std::int64_t last_utime_ = 0;
  Eigen::Vector3d filtered_ = Eigen::Vector3d::Zero();  // specific force in the base frame
};

struct GyroConfig {
  Eigen::Matrix3d rotation_base_sensor = Eigen::Matrix3d::Identity();
  double stale_after = 0.1;  ///< s: older readings count as no rotation information
};

/// Angular rate from the gyro and its derivative by finite differences of successive readings.
class GyroEstimator {
 public:
  explicit GyroEstimator(const GyroConfig& config = {}) : config_(config) {}
  Verdict offer(std::int64_t utime, const double angular_velocity[3]) noexcept;

  struct Estimate {
    Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();      ///< rad/s, base frame
    Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();  ///< rad/s^2, base frame
    bool valid = false;  ///< false: none yet or stale; both are then zero
  };
  Estimate at(std::int64_t now_utime) const noexcept;
  void reset() noexcept { readings_ = 0; }

 private:
  GyroConfig config_;
  int readings_ = 0;
  std::int64_t last_utime_ = 0;
  Eigen::Vector3d rate_ = Eigen::Vector3d::Zero(), acceleration_ = Eigen::Vector3d::Zero();
};

}  // namespace gravcomp::controller
