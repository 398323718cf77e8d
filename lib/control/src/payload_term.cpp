#include "gravcomp/control/payload_term.hpp"

#include <algorithm>
#include <cmath>

#include "gravcomp/control/config_error.hpp"

namespace gravcomp::control {

const char* payloadStateName(PayloadState state) noexcept {
  switch (state) {
    case PayloadState::None: return "none";
    case PayloadState::Estimating: return "estimating";
    case PayloadState::Applied: return "applied";
    case PayloadState::Rejected: return "rejected";
    case PayloadState::Contradicted: return "contradicted";
  }
  return "unknown";
}

PayloadTerm::PayloadTerm(const Chain<double, Dynamic>& chain, const PayloadTermConfig& config) : config_(config) {
  for (double v : {config.torque_rate, config.max_sigma_mass, config.max_sigma_com})
    if (!(v > 0) || !std::isfinite(v)) throw ConfigError("the payload term's rate and sigma thresholds must be positive and finite");
  estimator_ = std::make_unique<PayloadEstimator>(chain, config.estimator);
  const int n = chain.size();
  term_ = goal_term_ = residual_ = level_term_ = Eigen::VectorXd::Zero(n);
}

bool PayloadTerm::trusted(const PayloadEstimate& e) const noexcept {
  if (!e.within_limits || !e.determined[0] || !(e.sigma[0] <= config_.max_sigma_mass)) return false;
  for (int i = 1; i < 4; ++i)
    if (e.determined[i] && !(e.sigma[i] <= config_.max_sigma_com)) return false;
  return true;
}

void PayloadTerm::reset() noexcept {
  estimator_->reset();
  applied_mass_ = goal_mass_ = 0.0;
  applied_com_ = goal_com_ = Eigen::Vector3d::Zero();
  sigma_ = Eigen::Vector4d::Constant(-1.0);
  latest_ = PayloadEstimate{};
  state_ = PayloadState::None;
  have_goal_ = false;
  last_t_ = -1.0;
  term_.setZero();
}

void PayloadTerm::tick(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot, double gyro_rate,
                       const Eigen::Vector3d& gravity_base, const Eigen::Vector3d& level, const Eigen::Ref<const Eigen::VectorXd>& pd,
                       const Eigen::Ref<const Eigen::VectorXd>& at, Eigen::Ref<Eigen::VectorXd> sg, Eigen::Ref<Eigen::VectorXd> dg,
                       Eigen::Ref<Eigen::VectorXd> exact) noexcept {
  if (!enabled()) return;
  const double dt = last_t_ >= 0 && t > last_t_ ? std::min(t - last_t_, 0.1) : 0.0;
  last_t_ = t;
  // What the arm needed beyond the model: the PD term and the payload term it already had.
  estimator_->torque(at, gravity_base, applied_mass_, applied_com_, term_);
  residual_ = pd + term_;
  estimator_->add(t, q, qdot, gyro_rate, gravity_base, residual_);
  const bool quiet = estimator_->quiet();
  if (quiet) {
    latest_ = estimator_->estimate();
    sigma_ = latest_.sigma;
  }
  if (config_.mode == PayloadTermConfig::Mode::Verify) {
    // The payload in use is the chain's: the residual should be none.
    switch (estimator_->verify()) {
      case PayloadCheck::NoStretch: state_ = estimator_->settling() ? PayloadState::Estimating : PayloadState::None; break;
      case PayloadCheck::Agrees: state_ = PayloadState::Applied; break;
      case PayloadCheck::Contradicts: state_ = PayloadState::Contradicted; break;
    }
    return;
  }
  if (quiet && latest_.stretches > 0) {
    if (trusted(latest_)) {
      goal_mass_ = std::max(latest_.mass, 0.0);  // a hair below zero is none
      goal_com_ = latest_.com;
      have_goal_ = true;
      state_ = PayloadState::Applied;
    } else {
      state_ = PayloadState::Rejected;
    }
  } else if (!have_goal_ && state_ == PayloadState::None && estimator_->settling()) {
    state_ = PayloadState::Estimating;
  }
  if (have_goal_) {
    // Toward the goal in (m, m c), in which the term is linear, by as much as the rate allows.
    estimator_->torque(at, gravity_base, goal_mass_, goal_com_, goal_term_);
    const double step = (goal_term_ - term_).cwiseAbs().maxCoeff(), allowed = config_.torque_rate * dt;
    const double share = step > allowed ? allowed / step : 1.0;
    const double mass = applied_mass_ + share * (goal_mass_ - applied_mass_);
    const Eigen::Vector3d moment = applied_mass_ * applied_com_ + share * (goal_mass_ * goal_com_ - applied_mass_ * applied_com_);
    applied_mass_ = mass;
    applied_com_ = mass > 1e-9 ? Eigen::Vector3d(moment / mass) : goal_com_;
    estimator_->torque(at, gravity_base, applied_mass_, applied_com_, term_);
  }
  dg += term_;
  exact += term_;
  estimator_->torque(at, level, applied_mass_, applied_com_, level_term_);
  sg += level_term_;
}

}  // namespace gravcomp::control
