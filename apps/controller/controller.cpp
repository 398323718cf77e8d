#include "controller.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "gravcomp/compensation.hpp"
#include "gravcomp/kinematics.hpp"
#include "gravcomp/rotating_base.hpp"
#include "gravcomp/sensor.hpp"

namespace gravcomp::controller {
namespace {
using Status = gravcomp_lcm::lcmt_controller_status;
constexpr int kMax = gravcomp_lcm::lcmt_joint_state::MAX_JOINTS;

void copyOut(const Eigen::VectorXd& v, double* out) noexcept {
  for (Eigen::Index i = 0; i < v.size(); ++i) out[i] = v[i];
  for (Eigen::Index i = v.size(); i < kMax; ++i) out[i] = 0.0;
}
}  // namespace

Mode parseMode(const std::string& name) {
  if (name == "pd") return Mode::PD;
  if (name == "pd+sg") return Mode::PD_SG;
  if (name == "pd+dg") return Mode::PD_DG;
  if (name == "dg") return Mode::DG;
  if (name == "sg") return Mode::SG;
  if (name == "pd+exact") return Mode::PD_EXACT;
  throw std::runtime_error("unknown mode '" + name + "' (pd, pd+sg, pd+dg, dg, sg, pd+exact)");
}

const char* modeName(Mode mode) {
  switch (mode) {
    case Mode::PD: return "pd";
    case Mode::PD_SG: return "pd+sg";
    case Mode::PD_DG: return "pd+dg";
    case Mode::DG: return "dg";
    case Mode::SG: return "sg";
    case Mode::PD_EXACT: return "pd+exact";
  }
  return "?";
}

Controller::Controller(const Chain<double, Dynamic>& chain, const ControllerConfig& config)
    : chain_(chain), config_(config), workspace_(chain), gravity_(config.accel), gyro_(config.gyro), target_(chain, config.target) {
  const int n = chain.size();
  if (n > kMax) throw std::runtime_error("the messages carry at most " + std::to_string(kMax) + " joints, the chain has " + std::to_string(n));
  if (config_.kp.rows() != n || config_.kp.cols() != n || config_.kd.rows() != n || config_.kd.cols() != n)
    throw std::runtime_error("the gains must be " + std::to_string(n) + " x " + std::to_string(n));
  if (!config_.kp.allFinite() || !config_.kd.allFinite()) throw std::runtime_error("the gains must be finite");
  if (config_.max_torque.size() == 0) config_.max_torque = chain.effortLimits();
  if (config_.max_torque.size() != n) throw std::runtime_error("max torque needs " + std::to_string(n) + " values");
  for (int i = 0; i < n; ++i)
    if (!(config_.max_torque[i] > 0) || !std::isfinite(config_.max_torque[i]))
      throw std::runtime_error("joint '" + chain.jointNames()[static_cast<std::size_t>(i)] +
                               "' has no finite, positive torque limit: give its URDF an effort limit, or --max-torque");
  if (config_.max_velocity.size() == 0) {
    config_.max_velocity.resize(n);
    for (int i = 0; i < n; ++i) {
      const bool revolute = chain.jointType(i) == JointType::Revolute;
      const double urdf = chain.velocityLimits()[i];
      config_.max_velocity[i] = std::isfinite(urdf) ? 2.0 * urdf : (revolute ? 50.0 : 5.0);
    }
  }
  if (config_.max_velocity.size() != n || !(config_.max_velocity.array() > 0).all())
    throw std::runtime_error("max velocity needs " + std::to_string(n) + " positive values");
  if (!(config_.limit_margin_rad >= 0) || !(config_.limit_margin_m >= 0)) throw std::runtime_error("the limit margins must be non-negative");
  for (Eigen::VectorXd* v : {&q_, &qdot_, &q_desired_, &error_, &pd_, &sg_, &dg_, &exact_, &total_}) *v = Eigen::VectorXd::Zero(n);
}

// A real arm stays within its joint limits (give or take the margin) and its speed limits; a
// state that does not is a wrong or hostile message, and nothing is commanded for it.
bool Controller::withinLimits(const gravcomp_lcm::lcmt_joint_state& state) const noexcept {
  for (int i = 0; i < chain_.size(); ++i) {
    const double margin = chain_.jointType(i) == JointType::Revolute ? config_.limit_margin_rad : config_.limit_margin_m;
    const double q = state.position[i];
    if (q < chain_.lowerLimits()[i] - margin || q > chain_.upperLimits()[i] + margin) return false;
    if (std::abs(state.velocity[i]) > config_.max_velocity[i]) return false;
  }
  return true;
}

bool Controller::aheadOfStates(std::int64_t reading_utime) const noexcept {
  return last_state_utime_ >= 0 &&
         static_cast<double>(reading_utime) - static_cast<double>(last_state_utime_) > config_.accel.stale_after * 1e6;
}

void Controller::onAccelerometer(const gravcomp_lcm::lcmt_accelerometer& reading) noexcept {
  if (aheadOfStates(reading.utime)) {
    ++rejected_time_;
    flag_next_ |= Status::FLAG_REJECTED_TIME;
    return;
  }
  switch (gravity_.offer(reading.utime, reading.specific_force)) {
    case Verdict::Accepted: break;
    case Verdict::NonFinite: ++rejected_nan_; flag_next_ |= Status::FLAG_REJECTED_NAN; break;
    case Verdict::OutOfRange: ++rejected_range_; flag_next_ |= Status::FLAG_REJECTED_RANGE; break;
  }
}

void Controller::onGyro(const gravcomp_lcm::lcmt_gyro& reading) noexcept {
  if (aheadOfStates(reading.utime)) {
    ++rejected_time_;
    flag_next_ |= Status::FLAG_REJECTED_TIME;
    return;
  }
  if (gyro_.offer(reading.utime, reading.angular_velocity) != Verdict::Accepted) {
    ++rejected_nan_;
    flag_next_ |= Status::FLAG_REJECTED_NAN;
  }
}

void Controller::fillCommon(std::int64_t now_utime, Status& status) noexcept {
  status.utime = now_utime;
  status.mode = static_cast<std::int8_t>(config_.mode);
  status.num_joints = chain_.size();
  status.rejected_nan = rejected_nan_;
  status.rejected_range = rejected_range_;
  status.rejected_size = rejected_size_;
  status.rejected_time = rejected_time_;
  status.rejected_limits = rejected_limits_;
  status.longest_plant_gap = longest_gap_;
}

bool Controller::tick(const gravcomp_lcm::lcmt_joint_state& state, std::int64_t now_utime,
                      gravcomp_lcm::lcmt_torque_command& command, Status& status) noexcept {
  const int n = chain_.size();
  fillCommon(now_utime, status);
  status.state_utime = state.utime;
  status.flags = flag_next_;
  flag_next_ = 0;
  if (state.num_joints != n) {
    ++rejected_size_;
    last_rejected_count_ = state.num_joints;
    status.rejected_size = rejected_size_;
    status.flags |= Status::FLAG_REJECTED_SIZE;
    return false;
  }
  bool finite = true;
  for (int i = 0; finite && i < n; ++i) finite = std::isfinite(state.position[i]) && std::isfinite(state.velocity[i]);
  if (!finite) {
    ++rejected_nan_;
    status.rejected_nan = rejected_nan_;
    status.flags |= Status::FLAG_REJECTED_NAN;
    return false;
  }
  if (!withinLimits(state)) {
    ++rejected_limits_;
    status.rejected_limits = rejected_limits_;
    status.flags |= Status::FLAG_REJECTED_LIMITS;
    return false;
  }
  // A new run id is a restarted plant: its old readings mean nothing now. Within one run the
  // clock only goes forward: an older state is late, replayed or forged, and is not answered.
  const bool new_run = !have_run_ || state.run_id != run_id_;
  if (!new_run && state.utime < last_state_utime_) {
    ++rejected_time_;
    status.rejected_time = rejected_time_;
    status.flags |= Status::FLAG_REJECTED_TIME;
    return false;
  }
  if (new_run && have_run_) {
    gravity_.reset();
    gyro_.reset();
    target_.reset();
  }
  if (new_run) start_utime_ = state.utime;
  have_run_ = true;
  run_id_ = state.run_id;
  last_state_utime_ = state.utime;
  for (int i = 0; i < n; ++i) {
    q_[i] = state.position[i];
    qdot_[i] = state.velocity[i];
  }
  target_.at((state.utime - start_utime_) * 1e-6, q_desired_);
  error_ = q_desired_ - q_;
  pd_.noalias() = config_.kp * error_;
  pd_.noalias() -= config_.kd * qdot_;

  const GravityEstimator::Estimate g = gravity_.at(state.utime);
  const GyroEstimator::Estimate w = gyro_.at(state.utime);
  BaseMotionState<double> base;
  base.specific_force = -g.gravity;
  base.sensor_position = config_.accel.position;
  base.angular_velocity = w.angular_velocity;
  base.angular_acceleration = w.angular_acceleration;
  // The states were checked; a term that still fails (an overflow) is zero, and flagged.
  const bool terms_ok = (compensation(chain_, workspace_, q_, levelGravity(config_.accel.level_gravity), sg_) == gravcomp::Status::Ok) &
                        (compensation(chain_, workspace_, q_, g.gravity, dg_) == gravcomp::Status::Ok) &
                        (exactCompensation(chain_, workspace_, q_, base, exact_) == gravcomp::Status::Ok);

  switch (config_.mode) {
    case Mode::PD: total_ = pd_; break;
    case Mode::PD_SG: total_ = pd_ + sg_; break;
    case Mode::PD_DG: total_ = pd_ + dg_; break;
    case Mode::DG: total_ = dg_; break;
    case Mode::SG: total_ = sg_; break;
    case Mode::PD_EXACT: total_ = pd_ + exact_; break;
  }
  bool clipped = false;
  for (int i = 0; i < n; ++i) {
    const double limited = std::clamp(total_[i], -config_.max_torque[i], config_.max_torque[i]);
    clipped = clipped || limited != total_[i];
    total_[i] = limited;
  }

  command.utime = now_utime;
  command.state_utime = state.utime;
  command.run_id = state.run_id;
  command.num_joints = n;
  copyOut(total_, command.torque);

  copyOut(q_desired_, status.target);
  copyOut(error_, status.position_error);
  copyOut(pd_, status.pd);
  copyOut(sg_, status.sg);
  copyOut(dg_, status.dg);
  copyOut(exact_, status.exact);
  copyOut(total_, status.total);
  for (int k = 0; k < 3; ++k) status.gravity[k] = g.gravity[k];
  status.sensor_age = g.age;
  const Eigen::Vector3d tool = forwardKinematics(chain_, workspace_, q_) == gravcomp::Status::Ok
                                   ? toolPosition(chain_, workspace_)
                                   : Eigen::Vector3d::Constant(std::nan(""));
  for (int k = 0; k < 3; ++k) {
    status.tool_position[k] = tool[k];
    status.tool_target[k] = target_.toolTarget()[k];
  }
  if (!terms_ok) status.flags |= Status::FLAG_TERM_FAILED;
  if (g.none) status.flags |= Status::FLAG_NO_SENSOR;
  if (g.stale) status.flags |= Status::FLAG_SENSOR_STALE;
  if (g.ramping) status.flags |= Status::FLAG_GRAVITY_RAMP;
  if (!w.valid) status.flags |= Status::FLAG_NO_GYRO;
  if (clipped) status.flags |= Status::FLAG_SATURATED;
  if (target_.ikLimited()) status.flags |= Status::FLAG_IK_LIMITED;
  ++ticks_;
  return true;
}

void Controller::reportGap(std::int64_t now_utime, std::int64_t gap_us, Status& status) noexcept {
  longest_gap_ = std::max(longest_gap_, gap_us);
  fillCommon(now_utime, status);
  status.flags = Status::FLAG_PLANT_GAP | flag_next_;
}

}  // namespace gravcomp::controller
