#include "gravcomp/control/sensor_estimators.hpp"

#include <algorithm>
#include <cmath>

#include "gravcomp/sensor.hpp"

namespace gravcomp::control {
namespace {
// Seconds from `then` to `now` (microsecond stamps), in double so no stamp can overflow.
double secondsBetween(std::int64_t then, std::int64_t now) noexcept {
  return (static_cast<double>(now) - static_cast<double>(then)) * 1e-6;
}

// Counts a refusal in `log` (if any) and returns it.
ReadingVerdict counted(RejectionLog* log, ReadingVerdict why) noexcept {
  if (!log) return why;
  switch (why) {
    case ReadingVerdict::NonFiniteInput: log->count(Rejection::NonFiniteInput); break;
    case ReadingVerdict::OutOfRange: log->count(Rejection::OutOfRange); break;
    case ReadingVerdict::BadTime: log->count(Rejection::BadTime); break;
    case ReadingVerdict::Accepted: break;
  }
  return why;
}
}  // namespace


ReadingVerdict GravityEstimator::offer(std::int64_t utime, const Eigen::Vector3d& reading) noexcept {
  if (!reading.allFinite()) return counted(log_, ReadingVerdict::NonFiniteInput);
  if (!plausibleSpecificForce(reading, config_.range)) return counted(log_, ReadingVerdict::OutOfRange);
  bool forgot = false;
  const bool in_time = handoff_.admit(utime, config_.max_lead, forgot);
  if (forgot) have_ = false;
  if (!in_time) return counted(log_, ReadingVerdict::BadTime);
  const Eigen::Vector3d in_base = config_.rotation_base_sensor * reading;
  if (!have_ || config_.lowpass_hz <= 0.0) {
    last_.specific_force_base = in_base;
  } else {
    const double dt = std::max(0.0, secondsBetween(last_.utime, utime));
    const double time_constant = 1.0 / (2.0 * M_PI * config_.lowpass_hz);  // s
    if (dt > 0) last_.specific_force_base += (dt / (time_constant + dt)) * (in_base - last_.specific_force_base);
  }
  have_ = true;
  last_.utime = utime;
  handoff_.publish(last_);
  return ReadingVerdict::Accepted;
}

GravityEstimator::Estimate GravityEstimator::at(std::int64_t now_utime) noexcept {
  Estimate e;
  const Eigen::Vector3d level = levelGravity(config_.level_gravity);
  const Snapshot* newest = handoff_.newest(now_utime, config_.max_lead);
  if (!newest) {
    e.gravity = level;
    return e;
  }
  e.none = false;
  e.age = std::max(0.0, secondsBetween(newest->utime, now_utime));
  e.gravity = -newest->specific_force_base;
  if (e.age > config_.stale_after) {
    e.stale = true;
    const double blend = config_.ramp_time > 0 ? std::min(1.0, (e.age - config_.stale_after) / config_.ramp_time) : 1.0;
    e.ramping = blend < 1.0;
    e.gravity = (1.0 - blend) * e.gravity + blend * level;
  }
  return e;
}

ReadingVerdict GyroEstimator::offer(std::int64_t utime, const Eigen::Vector3d& reading) noexcept {
  if (!reading.allFinite()) return counted(log_, ReadingVerdict::NonFiniteInput);
  if (!(reading.array().abs() < config_.range).all()) return counted(log_, ReadingVerdict::OutOfRange);
  bool forgot = false;
  const bool in_time = handoff_.admit(utime, config_.max_lead, forgot);
  if (forgot) have_ = false;
  if (!in_time) return counted(log_, ReadingVerdict::BadTime);
  const Eigen::Vector3d in_base = config_.rotation_base_sensor * reading;
  const double dt = have_ ? secondsBetween(last_.utime, utime) : 0.0;
  if (have_ && dt > 0 && dt <= config_.stale_after) last_.acceleration = (in_base - last_.rate) / dt;
  else if (!have_ || dt > 0) last_.acceleration.setZero();  // a repeated stamp keeps the last derivative
  const double size = last_.acceleration.norm();
  if (size > config_.max_angular_acceleration) last_.acceleration *= config_.max_angular_acceleration / size;
  last_.rate = in_base;
  last_.utime = utime;
  have_ = true;
  handoff_.publish(last_);
  return ReadingVerdict::Accepted;
}

GyroEstimator::Estimate GyroEstimator::at(std::int64_t now_utime) noexcept {
  Estimate e;
  const Snapshot* newest = handoff_.newest(now_utime, config_.max_lead);
  if (!newest || secondsBetween(newest->utime, now_utime) > config_.stale_after) return e;
  e.valid = true;
  e.angular_velocity = newest->rate;
  e.angular_acceleration = newest->acceleration;
  return e;
}

}  // namespace gravcomp::control
