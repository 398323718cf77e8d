#include "gravcomp/control/targets.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/LU>

#include "gravcomp/kinematics.hpp"

namespace gravcomp::control {

namespace {
// The configuration of the joint-space targets and of the Cartesian path's cycles.
void checkPaths(int n, const TargetConfig& config) {
  if (config.home.size() != n || !config.home.allFinite())
    throw ConfigError("the home pose needs " + std::to_string(n) + " finite joint positions");
  if (!(config.period > 0)) throw ConfigError("the trajectory period must be positive");
  if (config.kind == TargetConfig::Kind::Cartesian && (config.cycles < 1 || config.cycles > 1000))
    throw ConfigError("the Cartesian path needs 1 to 1000 cycles per axis");
  if (config.kind == TargetConfig::Kind::JointSine && config.sine_amplitude.size() != n)
    throw ConfigError("the joint sine needs " + std::to_string(n) + " amplitudes");
  if (config.kind == TargetConfig::Kind::JointWaypoints) {
    if (config.waypoints.size() < 2) throw ConfigError("a joint trajectory needs at least two waypoints");
    for (std::size_t k = 0; k < config.waypoints.size(); ++k) {
      if (config.waypoints[k].size() != n + 1) throw ConfigError("each waypoint needs a time and " + std::to_string(n) + " joint positions");
      if (k > 0 && !(config.waypoints[k][0] > config.waypoints[k - 1][0])) throw ConfigError("waypoint times must increase");
    }
  }
}
}  // namespace

TargetGenerator::TargetGenerator(const Chain<double, Dynamic>& chain, const TargetConfig& config)
    : chain_(chain), config_(config), workspace_(chain), jacobian_(6, chain.size()), ik_q_(config.home), step_(chain.size()) {
  checkPaths(chain.size(), config_);
  if (config_.kind == TargetConfig::Kind::HoldSequence) prepareHoldSequence();
  if (forwardKinematics(chain_, workspace_, config_.home) != Status::Ok)
    throw ConfigError("the home pose is not a finite pose of this chain");
  home_tool_ = toolPosition(chain_, workspace_);
  tool_target_ = home_tool_;
  if (config_.kind == TargetConfig::Kind::Cartesian) fitCartesianAmplitude();
}

// Checks the poses and the times, and places the approach points: each pose offset by
// `approach` below and above, within the joint limits.
void TargetGenerator::prepareHoldSequence() {
  const int n = chain_.size();
  if (config_.hold_poses.empty()) throw ConfigError("the holds target needs at least one pose");
  if (!(config_.move_time > 0) || !(config_.hold_time > 0) || !std::isfinite(config_.move_time + config_.hold_time))
    throw ConfigError("the holds target needs positive move and hold times");
  if (config_.approach.size() == 0) {
    config_.approach.resize(n);
    for (int i = 0; i < n; ++i) config_.approach[i] = chain_.jointType(i) == JointType::Revolute ? 0.05 : 0.01;
  }
  if (config_.approach.size() != n || !config_.approach.allFinite() || (config_.approach.array() < 0).any())
    throw ConfigError("the approach offsets need " + std::to_string(n) + " non-negative numbers");
  for (const Eigen::VectorXd& pose : config_.hold_poses) {
    if (pose.size() != n || !pose.allFinite()) throw ConfigError("each hold pose needs " + std::to_string(n) + " finite joint positions");
    if ((pose.array() < chain_.lowerLimits().array()).any() || (pose.array() > chain_.upperLimits().array()).any())
      throw ConfigError("a hold pose lies outside the joint limits");
    for (double side : {-1.0, 1.0})
      approach_points_.push_back((pose + side * config_.approach).cwiseMax(chain_.lowerLimits()).cwiseMin(chain_.upperLimits()));
  }
}

// The largest amplitude up to the wanted one whose whole path stays inside the limits.
void TargetGenerator::fitCartesianAmplitude() {
  double lo = 0.0, hi = config_.amplitude;
  if (pathFits(hi)) lo = hi;
  else
    for (int k = 0; k < 20; ++k) {
      const double mid = 0.5 * (lo + hi);
      (pathFits(mid) ? lo : hi) = mid;
    }
  amplitude_ = lo;
  ik_q_ = config_.home;
}

double cartesianLegEnvelope(double t_leg, double leg, double period, double* slope) noexcept {
  const double ramp = 0.25 * period;
  double e = 1.0, de = 0.0;
  const double from_edge = std::min(t_leg, leg - t_leg);
  if (from_edge <= 0.0) {
    e = 0.0;
  } else if (from_edge < ramp) {
    const double s = from_edge / ramp;
    e = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    de = 30.0 * s * s * (1.0 - s) * (1.0 - s) / ramp * (t_leg < leg - t_leg ? 1.0 : -1.0);
  }
  if (slope) *slope = de;
  return e;
}

// Along axis k during leg k: A sin(w t_leg) times cartesianLegEnvelope, so each leg starts and
// ends at home at rest and the path has no velocity or acceleration step between legs.
Eigen::Vector3d TargetGenerator::cartesianPoint(double t, double amplitude) const noexcept {
  const double leg = config_.cycles * config_.period;
  Eigen::Vector3d point = home_tool_;
  if (t < 0 || t >= 3 * leg) return point;
  const int axis = std::min(2, static_cast<int>(t / leg));  // rounding can give 3 just below 3 legs
  const double t_leg = t - axis * leg;
  point[axis] += amplitude * std::sin(2.0 * M_PI * t_leg / config_.period) * cartesianLegEnvelope(t_leg, leg, config_.period);
  return point;
}

Eigen::Vector3d TargetGenerator::cartesianVelocity(double t, double amplitude) const noexcept {
  const double leg = config_.cycles * config_.period;
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  if (t < 0 || t >= 3 * leg) return velocity;
  const int axis = std::min(2, static_cast<int>(t / leg));  // rounding can give 3 just below 3 legs
  const double t_leg = t - axis * leg, w = 2.0 * M_PI / config_.period;
  double slope = 0.0;
  const double e = cartesianLegEnvelope(t_leg, leg, config_.period, &slope);
  velocity[axis] = amplitude * (w * std::cos(w * t_leg) * e + std::sin(w * t_leg) * slope);
  return velocity;
}

void TargetGenerator::jointVelocity(const Eigen::Vector3d& tool_velocity, const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> qdot) noexcept {
  qdot.setZero();
  if (forwardKinematics(chain_, workspace_, q) != Status::Ok || toolJacobian(chain_, workspace_, jacobian_) != Status::Ok) return;
  const auto j = jacobian_.topRows<3>();
  const Eigen::Matrix3d jjt = j * j.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
  const Eigen::Vector3d y = jjt.inverse() * tool_velocity;
  qdot.noalias() = j.transpose() * y;
}

double TargetGenerator::solveIk(const Eigen::Vector3d& point, Eigen::Ref<Eigen::VectorXd> q, int iterations) noexcept {
  double distance = 0.0;
  for (int k = 0; k < iterations; ++k) {
    if (forwardKinematics(chain_, workspace_, q) != Status::Ok) return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d error = point - toolPosition(chain_, workspace_);
    distance = error.norm();
    if (distance < 1e-9) break;
    if (toolJacobian(chain_, workspace_, jacobian_) != Status::Ok) return std::numeric_limits<double>::infinity();
    // dq = J^T (J J^T + lambda^2 I)^-1 e, J the 3 x n position rows.
    const auto j = jacobian_.topRows<3>();
    const Eigen::Matrix3d jjt = j * j.transpose() + 1e-6 * Eigen::Matrix3d::Identity();
    const Eigen::Vector3d y = jjt.inverse() * error;
    step_.noalias() = j.transpose() * y;
    q += step_;
    q = q.cwiseMax(chain_.lowerLimits()).cwiseMin(chain_.upperLimits());
  }
  return distance;
}

bool TargetGenerator::pathFits(double amplitude) {
  Eigen::VectorXd q = config_.home;
  const double total = 3.0 * config_.cycles * config_.period, dt = config_.period / 200.0;
  for (double t = 0; t < total; t += dt) {
    if (solveIk(cartesianPoint(t, amplitude), q, 20) > 1e-5) return false;
    // Touching a limit exactly means the solver was clamped there.
    if (((q - chain_.lowerLimits()).array() <= 0).any() || ((chain_.upperLimits() - q).array() <= 0).any()) return false;
  }
  return true;
}

// Visit v (pose v / 2, from below for even v): from the previous pose (home at first) to the
// approach point on a cosine profile, then on to the pose on s(u) = 1 - (1-u)^4 (1 + 4u), whose
// speed and deceleration both fade to nothing at the pose: each half of move_time, then still. A
// joint with much reflected inertia would otherwise overshoot and stop coming back, so that the
// friction its hold keeps has the wrong sign for its side.
void TargetGenerator::holdSequenceAt(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const noexcept {
  const auto& poses = config_.hold_poses;
  const double visit_time = config_.move_time + config_.hold_time, half = 0.5 * config_.move_time;
  const long visits = static_cast<long>(2 * poses.size());
  const double clock = std::max(t, 0.0);
  const long visit = static_cast<long>(std::min(clock / visit_time, 1e15));
  const std::size_t index = static_cast<std::size_t>(visit % visits);
  const Eigen::VectorXd& pose = poses[index / 2];
  const Eigen::VectorXd& via = approach_points_[index];
  const Eigen::VectorXd& previous = visit == 0 ? config_.home : poses[static_cast<std::size_t>((visit - 1) % visits) / 2];
  const double local = clock - static_cast<double>(visit) * visit_time;
  const auto blend = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b, double s) {
    q = a + (b - a) * (0.5 - 0.5 * std::cos(M_PI * s));
    qdot = (b - a) * (0.5 * M_PI * std::sin(M_PI * s) / half);
  };
  if (local < half) blend(previous, via, local / half);
  else if (local < config_.move_time) {
    const double u = (local - half) / half, r = 1.0 - u;
    q = via + (pose - via) * (1.0 - r * r * r * r * (1.0 + 4.0 * u));
    qdot = (pose - via) * (20.0 * u * r * r * r / half);
  }
  else {
    q = pose;
    qdot.setZero();
  }
}

HoldPhase TargetGenerator::holdPhase(double t) const noexcept {
  HoldPhase phase;
  if (config_.kind != TargetConfig::Kind::HoldSequence || !(t >= 0)) return phase;
  const double visit_time = config_.move_time + config_.hold_time;
  const long visit = static_cast<long>(std::min(t / visit_time, 1e15));
  if (t - static_cast<double>(visit) * visit_time < config_.move_time) return phase;  // still moving
  phase.pair = visit / 2;
  phase.side = visit % 2 == 0 ? -1 : 1;  // even visits come from below (holdSequenceAt)
  return phase;
}

// Linear between waypoints (the segment's slope as the velocity, the earlier segment at a
// waypoint's own time); before the first and after the last, that waypoint at rest. qdot must
// be zero on entry.
void TargetGenerator::waypointsAt(double t, Eigen::Ref<Eigen::VectorXd> q, Eigen::Ref<Eigen::VectorXd> qdot) const noexcept {
  const auto& w = config_.waypoints;
  const Eigen::Index n = q.size();
  if (t <= w.front()[0]) {
    q = w.front().tail(n);
    return;
  }
  for (std::size_t k = 1; k < w.size(); ++k) {
    if (t <= w[k][0]) {
      const double span = w[k][0] - w[k - 1][0];
      const double s = (t - w[k - 1][0]) / span;
      q = (1.0 - s) * w[k - 1].tail(n) + s * w[k].tail(n);
      qdot = (w[k].tail(n) - w[k - 1].tail(n)) / span;
      return;
    }
  }
  q = w.back().tail(n);
}

void TargetGenerator::at(double t, Eigen::Ref<Eigen::VectorXd> q_desired, Eigen::Ref<Eigen::VectorXd> qdot_desired) noexcept {
  ik_limited_ = false;
  qdot_desired.setZero();
  switch (config_.kind) {
    case TargetConfig::Kind::Hold:
      q_desired = config_.home;
      return;
    case TargetConfig::Kind::JointSine: {
      const double w = 2.0 * M_PI / config_.period;
      for (Eigen::Index i = 0; i < q_desired.size(); ++i) {
        q_desired[i] = config_.home[i] + config_.sine_amplitude[i] * std::sin(w * t);
        qdot_desired[i] = config_.sine_amplitude[i] * w * std::cos(w * t);
      }
      return;
    }
    case TargetConfig::Kind::JointWaypoints:
      waypointsAt(t, q_desired, qdot_desired);
      return;
    case TargetConfig::Kind::HoldSequence:
      holdSequenceAt(t, q_desired, qdot_desired);
      return;
    case TargetConfig::Kind::Cartesian:
      tool_target_ = cartesianPoint(t, amplitude_);
      ik_limited_ = solveIk(tool_target_, ik_q_, 3) > 1e-4;
      q_desired = ik_q_;
      jointVelocity(cartesianVelocity(t, amplitude_), ik_q_, qdot_desired);
      return;
  }
}

}  // namespace gravcomp::control
