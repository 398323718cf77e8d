#include "gravcomp/control/controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/LU>

#include "gravcomp/compensation.hpp"
#include "gravcomp/kinematics.hpp"
#include "gravcomp/rotating_base.hpp"
#include "gravcomp/sensor.hpp"

namespace gravcomp::control {
namespace {
std::string count(int n) { return std::to_string(n); }

bool positiveFinite(const Eigen::VectorXd& v) { return v.allFinite() && (v.array() > 0).all(); }

// The per-joint limits the controller needs, from the configuration or the URDF.
void resolveLimits(const Chain<double, Dynamic>& chain, ControllerConfig& c) {
  const int n = chain.size();
  if (c.max_torque.size() == 0) c.max_torque = chain.effortLimits();
  if (c.max_torque.size() != n) throw ConfigError("max torque needs " + count(n) + " values");
  for (int i = 0; i < n; ++i)
    if (!(c.max_torque[i] > 0) || !std::isfinite(c.max_torque[i]))
      throw ConfigError("joint '" + chain.jointNames()[static_cast<std::size_t>(i)] +
                        "' has no finite, positive torque limit: give its URDF an effort limit, or a max torque");
  if (c.max_velocity.size() == 0) {
    c.max_velocity.resize(n);
    for (int i = 0; i < n; ++i) {
      const double urdf = chain.velocityLimits()[i];
      c.max_velocity[i] = std::isfinite(urdf) && urdf > 0 ? 2.0 * urdf : (chain.jointType(i) == JointType::Revolute ? 50.0 : 5.0);
    }
  }
  if (c.max_velocity.size() != n || !positiveFinite(c.max_velocity))
    throw ConfigError("max velocity needs " + count(n) + " finite, positive values");
  if (!(c.limit_margin_rad >= 0) || !(c.limit_margin_m >= 0) || !std::isfinite(c.limit_margin_rad) || !std::isfinite(c.limit_margin_m))
    throw ConfigError("the limit margins must be finite and non-negative");
  const RunClockSettings& k = c.clock;
  for (double v : {k.step_slack, k.repeat_spacing, k.takeover_silence, k.max_trajectory_step})
    if (!(v > 0) || !(v <= 1e6)) throw ConfigError("the clock's slack, silence and trajectory step must be positive and at most 1e6 s");
  if (!(k.rate_tolerance >= 1) || !(k.rate_tolerance <= 1e6)) throw ConfigError("the clock's rate tolerance must be from 1 to 1e6");
  if (k.confirm_states < 1 || k.confirm_states > 1000000) throw ConfigError("confirming a new run takes 1 to 1e6 states");
}

void checkSensors(const AccelerometerConfig& a, const GyroConfig& g) {
  if (!a.rotation_base_sensor.allFinite() || !a.position.allFinite() || !g.rotation_base_sensor.allFinite())
    throw ConfigError("the sensor mountings must be finite");
  if (!(a.range > 0) || !(a.stale_after > 0) || !(a.ramp_time >= 0) || !(a.level_gravity > 0) || !(a.lowpass_hz >= 0) ||
      !(g.stale_after > 0) || !(g.range > 0) || !(g.max_angular_acceleration >= 0) || !(a.max_lead >= 0) || !(g.max_lead >= 0))
    throw ConfigError("the sensor range, staleness, ramp, level gravity and cutoff must be positive");
  if (!(a.lowpass_hz <= 1e6) || !(a.level_gravity < 1e6)) throw ConfigError("the low-pass cutoff must be at most 1 MHz and level gravity below 1e6 m/s^2");
}

// Everything checked and the limits resolved, before any member is built from it.
ControllerConfig validated(const Chain<double, Dynamic>& chain, ControllerConfig c) {
  const int n = chain.size();
  if (c.kp.rows() != n || c.kp.cols() != n || c.kd.rows() != n || c.kd.cols() != n)
    throw ConfigError("the gains must be " + count(n) + " x " + count(n));
  if (!c.kp.allFinite() || !c.kd.allFinite()) throw ConfigError("the gains must be finite");
  resolveLimits(chain, c);
  checkSensors(c.accel, c.gyro);
  if (c.max_motor_torque.size() > 0 && (c.transmission.size() == 0 || c.max_motor_torque.size() != n || !positiveFinite(c.max_motor_torque)))
    throw ConfigError("motor torque limits need the transmission and " + count(n) + " finite, positive values");
  return c;
}
}  // namespace

Controller::Controller(const Chain<double, Dynamic>& chain, const ControllerConfig& config)
    : chain_(chain),
      config_(validated(chain, config)),
      workspace_(chain),
      gravity_(config_.accel, &log_),
      gyro_(config_.gyro, &log_),
      target_(chain, config_.target),
      clock_(config_.clock) {
  const int n = chain.size();
  if (config_.transmission.size() > 0) {
    const Eigen::MatrixXd& t = config_.transmission;
    if (t.rows() != n || t.cols() != n || !t.allFinite()) throw ConfigError("the transmission must be a finite " + count(n) + " x " + count(n) + " matrix");
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(t);
    // Ill-conditioned or with an inverse that overflows, it would turn finite torques into infinite ones.
    if (!lu.isInvertible() || lu.rcond() < 1e-12) throw ConfigError("the transmission is singular or nearly so: some joint has no motor");
    motor_from_joint_torque_ = lu.inverse().transpose();
    if (!motor_from_joint_torque_.allFinite() || motor_from_joint_torque_.cwiseAbs().maxCoeff() > 1e150)
      throw ConfigError("the transmission's inverse is not representable");
    joint_from_motor_torque_ = t.transpose();
    out_.motor_torque = Eigen::VectorXd::Zero(n);
  }
  if (config_.joint_estimate == ControllerConfig::JointEstimate::Elastic) {
    if (config_.transmission.size() == 0) throw ConfigError("the elastic joint estimate needs the transmission (the joint state is T^-1 of the motors)");
    elastic_.emplace(config_.transmission, config_.cable_stiffness);
  } else if (config_.cable_stiffness.size() > 0 && (config_.cable_stiffness.size() != n || !positiveFinite(config_.cable_stiffness))) {
    throw ConfigError("the cable stiffness needs " + count(n) + " finite, positive values");
  }
  if (config_.payload.mode != PayloadTermConfig::Mode::Off) {
    if (config_.mode != Mode::PD_DG && config_.mode != Mode::PD_SG && config_.mode != Mode::PD_EXACT)
      throw ConfigError("payload estimation needs a mode with a PD term (pd+dg, pd+sg or pd+exact): it estimates from what PD holds");
    payload_.emplace(chain, config_.payload);
  }
  for (Eigen::VectorXd* v : {&q_, &qdot_, &unclipped_, &out_.torque, &out_.target, &out_.target_velocity, &out_.position_error,
                             &out_.velocity_error, &out_.pd, &out_.sg, &out_.dg, &out_.exact, &out_.estimated_position, &out_.payload})
    *v = Eigen::VectorXd::Zero(n);
  out_.gravity = levelGravity(config_.accel.level_gravity);
}

TickVerdict Controller::reject(Rejection why, TickVerdict verdict) noexcept {
  log_.count(why);
  return verdict;
}

// A real arm stays within its joint limits (give or take the margin) and its speed limits; a
// state that does not is a wrong or hostile message, and nothing is commanded for it.
bool Controller::withinLimits(const JointState& state) const noexcept {
  for (int i = 0; i < chain_.size(); ++i) {
    const double margin = chain_.jointType(i) == JointType::Revolute ? config_.limit_margin_rad : config_.limit_margin_m;
    const double q = state.position[i];
    if (q < chain_.lowerLimits()[i] - margin || q > chain_.upperLimits()[i] + margin) return false;
    if (std::abs(state.velocity[i]) > config_.max_velocity[i]) return false;
  }
  return true;
}

void Controller::restart() noexcept {
  gravity_.reset();
  gyro_.reset();
  target_.reset();
  if (payload_) payload_->reset();  // a new run: whatever tool it has is unknown again
}

TickVerdict Controller::checkContent(const JointState& state) noexcept {
  const int n = chain_.size();
  if (state.position.size() != n || state.velocity.size() != n) {
    last_rejected_count_ = static_cast<long>(state.position.size());
    return reject(Rejection::SizeMismatch, TickVerdict::SizeMismatch);
  }
  if (!state.position.allFinite() || !state.velocity.allFinite()) return reject(Rejection::NonFiniteInput, TickVerdict::NonFiniteInput);
  if (!withinLimits(state)) return reject(Rejection::BeyondLimits, TickVerdict::BeyondLimits);
  return TickVerdict::Commanded;
}

TickVerdict Controller::screen(const JointState& state) noexcept { return checkContent(state); }

TickVerdict Controller::admit(const JointState& state, std::int64_t now_us) noexcept {
  const TickVerdict content = checkContent(state);
  if (content != TickVerdict::Commanded) return content;
  const bool first = !clock_.started();
  const RunClock::Arrival when = clock_.judge(state.utime, state.run_id, now_us);
  log_.count(Rejection::BadTime, clock_.takeDiscarded());
  switch (when) {
    case RunClock::Arrival::Older: return reject(Rejection::BadTime, TickVerdict::BadTime);
    case RunClock::Arrival::Pending: return TickVerdict::Unconfirmed;
    case RunClock::Arrival::Repeat:
      if (answered_) return TickVerdict::Repeated;
      break;
    case RunClock::Arrival::Restart:
      if (!first) restart();
      break;
    case RunClock::Arrival::Continue:
    case RunClock::Arrival::Resync: break;
  }
  gravity_.noteState(state.utime);
  gyro_.noteState(state.utime);
  return TickVerdict::Commanded;
}

TickVerdict Controller::tick(const JointState& state, std::int64_t now_us) noexcept {
  const TickVerdict verdict = admit(state, now_us);
  if (verdict == TickVerdict::Repeated) {  // the last command stands, and so does its report
    out_.state_utime = state.utime;
    return verdict;
  }
  out_.state_utime = state.utime;
  tick_flags_ = 0;
  if (verdict == TickVerdict::Commanded) {
    out_.run_id = state.run_id;
    computeTerms(state);
    applyModeAndLimits();
    describe();
    ++ticks_;
    answered_ = true;
  }
  finishFlags();
  return verdict;
}

void Controller::computeTerms(const JointState& state) noexcept {
  const GravityEstimator::Estimate g = gravity_.at(state.utime);
  q_ = state.position;
  if (elastic_ && !elastic_->estimate(chain_, workspace_, state.position, g.gravity, q_).converged) tick_flags_ |= flag::kEstimateFailed;
  out_.estimated_position = q_;
  qdot_ = state.velocity;
  const double run_time = static_cast<double>(clock_.runMicros()) * 1e-6;
  target_.at(run_time, out_.target, out_.target_velocity);
  out_.hold = target_.holdPhase(run_time);
  out_.position_error = out_.target - q_;
  if (config_.damping == Damping::VelocityError) out_.velocity_error = out_.target_velocity - qdot_;
  else out_.velocity_error = -qdot_;
  out_.pd.noalias() = config_.kp * out_.position_error;
  out_.pd.noalias() += config_.kd * out_.velocity_error;

  const GyroEstimator::Estimate w = gyro_.at(state.utime);
  BaseSensorReadings<double> base;
  base.specific_force = -g.gravity;
  base.sensor_position = config_.accel.position;
  base.angular_velocity = w.angular_velocity;
  base.angular_acceleration = w.angular_acceleration;
  // The state was checked; a term that still fails (an overflow) is zero, and flagged.
  const Eigen::VectorXd& at = config_.gravity_at == ControllerConfig::GravityAt::Desired ? out_.target : q_;
  const bool terms_ok = (compensation(chain_, workspace_, at, levelGravity(config_.accel.level_gravity), out_.sg) == Status::Ok) &
                        (compensation(chain_, workspace_, at, g.gravity, out_.dg) == Status::Ok) &
                        (exactCompensation(chain_, workspace_, at, base, out_.exact) == Status::Ok);
  if (payload_) {
    const double rate = w.valid ? w.angular_velocity.norm() : std::nan("");
    payload_->tick(run_time, q_, qdot_, rate, g.gravity, levelGravity(config_.accel.level_gravity), out_.pd, at, out_.sg, out_.dg, out_.exact);
    out_.payload = payload_->term();
    out_.payload_mass = payload_->mass();
    out_.payload_com = payload_->com();
    out_.payload_sigma = payload_->sigma();
    out_.payload_state = payload_->state();
  }
  out_.gravity = g.gravity;
  out_.sensor_age = g.age;
  if (!terms_ok) tick_flags_ |= flag::kTermFailed;
  if (g.none) tick_flags_ |= flag::kNoSensor;
  if (g.stale) tick_flags_ |= flag::kSensorStale;
  if (g.ramping) tick_flags_ |= flag::kGravityRamp;
  if (!w.valid) tick_flags_ |= flag::kNoGyro;
}

// The mode's sum, then the limits: each joint clipped to its torque limit; with motor limits,
// the whole command scaled down until every motor is within its own (scaling keeps the joint
// limits and the command's direction).
void Controller::applyModeAndLimits() noexcept {
  switch (config_.mode) {
    case Mode::PD: unclipped_ = out_.pd; break;
    case Mode::PD_SG: unclipped_ = out_.pd + out_.sg; break;
    case Mode::PD_DG: unclipped_ = out_.pd + out_.dg; break;
    case Mode::DG: unclipped_ = out_.dg; break;
    case Mode::SG: unclipped_ = out_.sg; break;
    case Mode::PD_EXACT: unclipped_ = out_.pd + out_.exact; break;
  }
  bool clipped = false;
  for (Eigen::Index i = 0; i < unclipped_.size(); ++i) {
    if (!std::isfinite(unclipped_[i])) {  // an overflow in the PD term: nothing justifies any torque
      unclipped_[i] = 0.0;
      tick_flags_ |= flag::kTermFailed;
    }
    out_.torque[i] = std::clamp(unclipped_[i], -config_.max_torque[i], config_.max_torque[i]);
    clipped = clipped || out_.torque[i] != unclipped_[i];
  }
  if (out_.motor_torque.size() > 0 && mapToMotors()) clipped = true;
  if (clipped) tick_flags_ |= flag::kSaturated;
}

// The motor torques of the clipped joint torques, the whole command scaled down to the motor
// limits if there are any; true when it was.
bool Controller::mapToMotors() noexcept {
  out_.motor_torque.noalias() = motor_from_joint_torque_ * out_.torque;
  if (!out_.motor_torque.allFinite()) {  // cannot happen with a checked transmission; never send it
    out_.torque.setZero();
    out_.motor_torque.setZero();
    tick_flags_ |= flag::kTermFailed;
  }
  if (config_.max_motor_torque.size() == 0) return false;
  double scale = 1.0;
  for (Eigen::Index i = 0; i < out_.motor_torque.size(); ++i)
    if (std::abs(out_.motor_torque[i]) > config_.max_motor_torque[i])
      scale = std::min(scale, config_.max_motor_torque[i] / std::abs(out_.motor_torque[i]));
  if (scale >= 1.0) return false;
  scale *= 1.0 - 4 * std::numeric_limits<double>::epsilon();  // the product must not round past a limit
  out_.torque *= scale;
  out_.motor_torque *= scale;
  return true;
}

void Controller::describe() noexcept {
  out_.tool_position = forwardKinematics(chain_, workspace_, q_) == Status::Ok ? toolPosition(chain_, workspace_)
                                                                               : Eigen::Vector3d::Constant(std::nan(""));
  out_.tool_target = target_.toolTarget();
  if (target_.ikLimited()) tick_flags_ |= flag::kIkLimited;
}

void Controller::finishFlags() noexcept {
  out_.flags = tick_flags_ | log_.takeFlags();
  out_.counters = log_.totals();
}

void Controller::reportGap(std::int64_t gap_us) noexcept {
  out_.longest_gap_us = std::max(out_.longest_gap_us, gap_us);
  tick_flags_ = flag::kPlantGap;
  finishFlags();
}

}  // namespace gravcomp::control
