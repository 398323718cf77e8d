#include "sensor_estimators.hpp"

#include <algorithm>
#include <cmath>

#include "gravcomp/sensor.hpp"

namespace gravcomp::controller {
namespace {
// Seconds from `then` to `now` (microsecond stamps), never negative and without int64 overflow.
double secondsSince(std::int64_t then, std::int64_t now) noexcept {
  return now > then ? (static_cast<double>(now) - static_cast<double>(then)) * 1e-6 : 0.0;
}
}  // namespace


Verdict GravityEstimator::offer(std::int64_t utime, const double f[3]) noexcept {
  const Eigen::Vector3d reading(f[0], f[1], f[2]);
  if (!reading.allFinite()) return Verdict::NonFinite;
  if (!plausibleSpecificForce(reading, config_.range)) return Verdict::OutOfRange;
  const Eigen::Vector3d in_base = config_.rotation_base_sensor * reading;
  if (!have_ || config_.lowpass_hz <= 0.0) {
    filtered_ = in_base;
  } else {
    const double dt = secondsSince(last_utime_, utime);
    const double tau = 1.0 / (2.0 * M_PI * config_.lowpass_hz);
    filtered_ += (dt / (tau + dt)) * (in_base - filtered_);
  }
  have_ = true;
  last_utime_ = utime;
  return Verdict::Accepted;
}

GravityEstimator::Estimate GravityEstimator::at(std::int64_t now_utime) const noexcept {
  Estimate e;
  const Eigen::Vector3d level = levelGravity(config_.level_gravity);
  if (!have_) {
    e.gravity = level;
    return e;
  }
  e.none = false;
  e.age = secondsSince(last_utime_, now_utime);
  e.gravity = -filtered_;
  if (e.age > config_.stale_after) {
    e.stale = true;
    const double blend = config_.ramp_time > 0 ? std::min(1.0, (e.age - config_.stale_after) / config_.ramp_time) : 1.0;
    e.ramping = blend < 1.0;
    e.gravity = (1.0 - blend) * e.gravity + blend * level;
  }
  return e;
}

Verdict GyroEstimator::offer(std::int64_t utime, const double w[3]) noexcept {
  const Eigen::Vector3d reading(w[0], w[1], w[2]);
  if (!reading.allFinite()) return Verdict::NonFinite;
  const Eigen::Vector3d in_base = config_.rotation_base_sensor * reading;
  const double dt = secondsSince(last_utime_, utime);
  if (readings_ > 0 && dt > 0 && dt <= config_.stale_after) acceleration_ = (in_base - rate_) / dt;
  else acceleration_.setZero();
  rate_ = in_base;
  last_utime_ = utime;
  readings_ = std::min(readings_ + 1, 2);
  return Verdict::Accepted;
}

GyroEstimator::Estimate GyroEstimator::at(std::int64_t now_utime) const noexcept {
  Estimate e;
  if (readings_ == 0 || secondsSince(last_utime_, now_utime) > config_.stale_after) return e;
  e.valid = true;
  e.angular_velocity = rate_;
  e.angular_acceleration = acceleration_;
  return e;
}

}  // namespace gravcomp::controller
