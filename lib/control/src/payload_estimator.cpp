#include "gravcomp/control/payload_estimator.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "gravcomp/regressor.hpp"

namespace gravcomp::control {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// An eigenvalue of the normal equations this far below the largest is a direction the stretches
// do not see; a component with more than this share of its weight there is undetermined.
constexpr double kUnseen = 1e-8, kUndeterminedShare = 0.01;
// The recent residual: an average over about 20 ticks, compared with the stretch's mean once it
// has kReferenceTicks.
constexpr long kReferenceTicks = 200;
constexpr double kRecentWeight = 1.0 / 20;

bool positiveFinite(double v) { return v > 0 && std::isfinite(v); }

}  // namespace

PayloadEstimator::PayloadEstimator(const Chain<double, Dynamic>& chain, const PayloadEstimatorConfig& config)
    : chain_(chain), config_(config), ws_(chain) {
  for (double v : {config.quiet_speed, config.quiet_rate, config.payload_max, config.payload_radius, config.torque_floor,
                   config.gravity_change, config.pose_change})
    if (!positiveFinite(v)) throw ConfigError("payload estimator: every setting must be positive and finite");
  if (!(config.settle_time >= 0) || !std::isfinite(config.settle_time))
    throw ConfigError("payload estimator: the settle time must be finite and not negative");
  const int n = chain.size();
  regressor_.setZero(n, kParametersPerLink * n);
  columns_.setZero(n, 4);
  start_q_.setZero(n);
  sum_r_.setZero(n);
  sum_r2_.setZero(n);
  last_r_.setZero(n);
  last_variance_.setZero(n);
  sum_y_.setZero(n, 4);
  last_y_.setZero(n, 4);
  scratch_y_.setZero(n, 4);
  scratch_r_.setZero(n);
  scratch_v_.setZero(n);
  recent_.setZero(n);
  regressor_q_.setZero(n);
  reference_spread_.setZero(n);
  tool_point_ = chain.linkRotation(n - 1).transpose() * chain.toolPointJoint();
}

void PayloadEstimator::add(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot,
                           double gyro_rate, const Eigen::Vector3d& gravity_base, const Eigen::Ref<const Eigen::VectorXd>& residual) noexcept {
  const int n = chain_.size();
  const bool usable = q.size() == n && qdot.size() == n && residual.size() == n && std::isfinite(t) && q.allFinite() &&
                      qdot.allFinite() && residual.allFinite() && gravity_base.allFinite() && gravity_base.norm() > 0;
  const bool still = usable && qdot.cwiseAbs().maxCoeff() < config_.quiet_speed && !(gyro_rate >= config_.quiet_rate);
  if (!still) {
    endStretch();
    quiet_since_ = -1.0;
    return;
  }
  if (quiet_since_ < 0) quiet_since_ = t;
  if (t - quiet_since_ < config_.settle_time) return;
  if (counting_) {
    const double turned = std::atan2(start_g_.cross(gravity_base).norm(), start_g_.dot(gravity_base));
    if ((q - start_q_).cwiseAbs().maxCoeff() > config_.pose_change || turned > config_.gravity_change) endStretch();
  }
  // A load that changes while the arm stays still (a tool put on a stiff arm): the recent residual
  // leaves the stretch's mean. The stretch ends there, and the next one settles first.
  // Its noise is the stretch's scatter over its first kReferenceTicks, before any such change.
  if (counting_) recent_ += kRecentWeight * (residual - recent_);
  if (counting_ && count_ == kReferenceTicks) {
    const double count = static_cast<double>(count_);
    reference_spread_ = ((sum_r2_ / count - (sum_r_ / count).cwiseAbs2()).cwiseMax(0.0)).cwiseSqrt();
  }
  if (counting_ && count_ > kReferenceTicks) {
    const double count = static_cast<double>(count_);
    for (Eigen::Index j = 0; j < residual.size(); ++j) {
      const double mean = sum_r_[j] / count;
      if (std::abs(recent_[j] - mean) > std::max(5.0 * config_.torque_floor, 4.0 * reference_spread_[j])) {
        endStretch();
        quiet_since_ = t;
        return;
      }
    }
  }
  // Y' at this tick: the last link's columns, the tool point folded into the mass column, the
  // first moment scaled by the radius (units comparable with the mass).
  if (!regressorAt(q, gravity_base)) {
    endStretch();
    return;
  }
  const int last = kParametersPerLink * (n - 1);
  columns_.col(0) = regressor_.col(last);
  columns_.col(0).noalias() += regressor_.middleCols<3>(last + 1) * tool_point_;
  columns_.rightCols<3>() = regressor_.middleCols<3>(last + 1) * config_.payload_radius;
  if (!counting_) {
    counting_ = true;
    recent_ = residual;
    start_q_ = q;
    start_g_ = gravity_base;
    sum_r_.setZero();
    sum_r2_.setZero();
    sum_y_.setZero();
    count_ = 0;
  }
  sum_y_ += columns_;
  sum_r_ += residual;
  sum_r2_ += residual.cwiseAbs2();
  ++count_;
}

// The stretch's mean Y' and r, and the variance of that mean residual per joint (its scatter
// over the count, plus the floor squared).
void PayloadEstimator::stretchMean(Eigen::Ref<Eigen::MatrixXd> y, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::VectorXd> variance) const noexcept {
  const double count = static_cast<double>(count_);
  y = sum_y_ / count;
  r = sum_r_ / count;
  variance = (((sum_r2_ / count - r.cwiseAbs2()).cwiseMax(0.0) / count).array() + config_.torque_floor * config_.torque_floor).matrix();
}

void PayloadEstimator::endStretch() noexcept {
  if (counting_ && count_ > 0) {
    stretchMean(last_y_, last_r_, last_variance_);
    if (changedSinceEnded(last_y_, last_r_, last_variance_)) {
      a_.setZero();
      b_.setZero();
      rr_ = 0.0;
      rows_ = 0;
      ended_ = 0;
    }
    // Weighted by the mean's variance per joint: a hold of the normal equations.
    accumulate(last_y_, last_r_, last_variance_, a_, b_, rr_);
    rows_ += static_cast<int>(last_y_.rows());
    ++ended_;
    have_last_ = true;
  }
  counting_ = false;
  count_ = 0;
}

// Every ended stretch and the one going on, as normal equations; how many stretches that is (the
// ended ones left out when the one going on says the payload changed since).
int PayloadEstimator::fold(Eigen::Matrix4d& a, Eigen::Vector4d& b) const noexcept {
  a = a_;
  b = b_;
  if (!counting_ || count_ == 0) return ended_;
  Eigen::MatrixXd& y = scratch_y_;
  Eigen::VectorXd &r = scratch_r_, &v = scratch_v_;
  stretchMean(y, r, v);
  int stretches = ended_ + 1;
  if (changedSinceEnded(y, r, v)) {
    a.setZero();
    b.setZero();
    stretches = 1;
  }
  double rr = 0.0;
  accumulate(y, r, v, a, b, rr);
  return stretches;
}

// phi from normal equations a, b: the prior plus what the seen directions say; their covariance,
// and the projector onto the unseen directions.
void PayloadEstimator::solve(const Eigen::Matrix4d& a, const Eigen::Vector4d& b, Eigen::Vector4d& phi, Eigen::Matrix4d& covariance,
                             Eigen::Matrix4d& unseen) const noexcept {
  phi = prior_;
  covariance.setZero();
  unseen.setZero();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(a);
  const Eigen::Vector4d lambda = eigen.eigenvalues();
  const Eigen::Vector4d gap = b - a * prior_;  // what the stretches say beyond the prior
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector4d v = eigen.eigenvectors().col(k);
    if (lambda[k] > kUnseen * lambda.maxCoeff() && lambda[k] > 0) {
      phi += v * (v.dot(gap) / lambda[k]);
      covariance += v * v.transpose() / lambda[k];
    } else {
      unseen += v * v.transpose();
    }
  }
}

// A stretch's mean rows into normal equations, each weighted by its variance.
void PayloadEstimator::accumulate(const Eigen::MatrixXd& y, const Eigen::VectorXd& r, const Eigen::VectorXd& v, Eigen::Matrix4d& a,
                                  Eigen::Vector4d& b, double& rr) noexcept {
  for (Eigen::Index j = 0; j < y.rows(); ++j) {
    const Eigen::RowVector4d row = y.row(j);
    a.noalias() += row.transpose() * row / v[j];
    b.noalias() += row.transpose() * (r[j] / v[j]);
    rr += r[j] * r[j] / v[j];
  }
}

// Whether a stretch's mean (y, r, variance v) and the ended stretches cannot be one payload: fitted
// together, the stretch misses on some joint by more than 3 sigma, or the ended ones by more than
// 3 sigma in the mean. Then the payload changed since (a tool change), and they no longer count.
bool PayloadEstimator::changedSinceEnded(const Eigen::MatrixXd& y, const Eigen::VectorXd& r, const Eigen::VectorXd& v) const noexcept {
  if (ended_ == 0) return false;
  Eigen::Matrix4d a = a_;
  Eigen::Vector4d b = b_;
  double rr = rr_;
  accumulate(y, r, v, a, b, rr);
  Eigen::Vector4d phi;
  Eigen::Matrix4d covariance, unseen;
  solve(a, b, phi, covariance, unseen);
  for (Eigen::Index j = 0; j < y.rows(); ++j) {
    const Eigen::RowVector4d row = y.row(j);
    if (std::abs(r[j] - row.dot(phi)) > 3.0 * std::sqrt(v[j])) return true;
  }
  const double ended_misfit = rr_ - 2.0 * phi.dot(b_) + phi.dot(a_ * phi);  // sum of squared misses over sigma^2
  return ended_misfit > 9.0 * rows_;
}

PayloadEstimate PayloadEstimator::estimate() const noexcept {
  PayloadEstimate out;
  Eigen::Matrix4d a;
  Eigen::Vector4d b;
  out.stretches = fold(a, b);
  Eigen::Vector4d phi = prior_;
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero(), unseen = Eigen::Matrix4d::Identity();
  if (out.stretches > 0) solve(a, b, phi, covariance, unseen);
  // Back to kg and m: c = radius * phi_c / m (the prior's c where the mass is too small to place it).
  out.mass = phi[0];
  const Eigen::Vector3d prior_com = prior_[0] > 0 ? Eigen::Vector3d(config_.payload_radius * prior_.tail<3>() / prior_[0]) : Eigen::Vector3d::Zero();
  out.com = out.mass > 1e-6 ? Eigen::Vector3d(config_.payload_radius * phi.tail<3>() / out.mass) : prior_com;
  for (int i = 0; i < 4; ++i) out.determined[i] = unseen(i, i) < kUndeterminedShare;
  // The centre of mass keeps the prior's component along each direction the stretches do not see
  // (for one pose in one gravity: along that gravity).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> directions(Eigen::Matrix3d(unseen.bottomRightCorner<3, 3>()));
  for (int k = 2; k >= 0; --k) {
    if (directions.eigenvalues()[k] < 0.5) break;
    const Eigen::Vector3d d = directions.eigenvectors().col(k);
    out.com += d * d.dot(prior_com - out.com);
    if (out.unseen_com_directions++ == 0) out.unseen_com = d;
  }
  out.sigma[0] = out.determined[0] ? std::sqrt(covariance(0, 0)) : kInfinity;
  for (int i = 1; i < 4; ++i) {
    if (!out.determined[i] || !(out.mass > 1e-6)) {
      out.sigma[i] = kInfinity;
      continue;
    }
    // c_i = R phi_i / m, to first order.
    const double ci = out.com[i - 1] / config_.payload_radius;
    const double variance = covariance(i, i) - 2 * ci * covariance(0, i) + ci * ci * covariance(0, 0);
    out.sigma[i] = config_.payload_radius * std::sqrt(std::max(variance, 0.0)) / out.mass;
  }
  // No payload, measured, comes out a hair either side of zero: within 2 sigma of 0 is none.
  const double none_within = std::isfinite(out.sigma[0]) ? 2.0 * out.sigma[0] : 0.0;
  out.within_limits = out.mass >= -none_within && out.mass <= config_.payload_max && out.com.norm() <= config_.payload_radius;
  return out;
}

void PayloadEstimator::set(double mass, const Eigen::Vector3d& com) noexcept {
  const bool good = std::isfinite(mass) && mass >= 0 && com.allFinite();
  prior_ << (good ? mass : 0.0), (good ? Eigen::Vector3d(mass * com / config_.payload_radius) : Eigen::Vector3d::Zero());
  a_.setZero();
  b_.setZero();
  rr_ = 0.0;
  rows_ = 0;
  ended_ = 0;
  counting_ = false;
  have_last_ = false;
  count_ = 0;
  quiet_since_ = -1.0;
}

PayloadCheck PayloadEstimator::verify() const noexcept {
  Eigen::MatrixXd& y = scratch_y_;
  Eigen::VectorXd &r = scratch_r_, &v = scratch_v_;
  if (counting_ && count_ > 0) {
    stretchMean(y, r, v);
  } else if (have_last_) {
    y = last_y_;
    r = last_r_;
    v = last_variance_;
  } else {
    return PayloadCheck::NoStretch;
  }
  for (Eigen::Index j = 0; j < y.rows(); ++j) {
    const Eigen::RowVector4d row = y.row(j);
    if (std::abs(r[j] - row.dot(prior_)) > 3.0 * std::sqrt(v[j])) return PayloadCheck::Contradicts;
  }
  return PayloadCheck::Agrees;
}

// Y(q, g) in regressor_, computed only when q or g differ from the last call's (a tick asks for
// the same point several times: the residual, the ramp's goal, the applied term).
bool PayloadEstimator::regressorAt(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity_base) noexcept {
  if (regressor_valid_ && q == regressor_q_ && gravity_base == regressor_g_) return true;
  regressor_valid_ = gravityRegressor(chain_, ws_, q, gravity_base, regressor_) == Status::Ok;
  if (regressor_valid_) {
    regressor_q_ = q;
    regressor_g_ = gravity_base;
  }
  return regressor_valid_;
}

bool PayloadEstimator::torque(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity_base, double mass,
                              const Eigen::Vector3d& com, Eigen::Ref<Eigen::VectorXd> out) noexcept {
  const int n = chain_.size();
  if (out.size() != n) return false;
  out.setZero();
  if (q.size() != n || !std::isfinite(mass) || !com.allFinite() || !regressorAt(q, gravity_base)) return false;
  const int last = kParametersPerLink * (n - 1);
  out.noalias() = regressor_.col(last) * mass;
  out.noalias() += regressor_.middleCols<3>(last + 1) * (mass * (tool_point_ + com));
  return true;
}

}  // namespace gravcomp::control
