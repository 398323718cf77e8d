#pragma once
// An unknown point payload on the tool link, estimated online from quiet stretches: its mass and
// its centre of mass, with sigma per parameter and the components the stretches so far cannot
// determine named and kept at their prior.
//
// The measurement is the residual torque r = tau - G_model(q, g_B): what the arm needs beyond the
// model without a payload (at rest, the PD term plus any payload term applied). A point mass m at
// c (from the tool point, in the last link's axes) adds Y'(q, g_B) phi with phi = (m, m c), where
// Y' is the last link's columns of the identification's regressor with the tool point folded in,
// so the estimate is linear. Only quiet stretches count: every joint slower than quiet_speed and
// the gyro below quiet_rate for settle_time, at one pose and one gravity; each stretch's mean is
// one hold of the normal equations. A stretch that misses what the earlier ones predict by more than
// 3 sigma means the payload changed (a tool change): the earlier ones are dropped; so does a
// stretch whose recent residual leaves its mean (a tool put on an arm too stiff to move for it). One pose in one gravity cannot see the centre of mass along
// gravity, nor (with every axis along gravity) the mass: those directions keep the prior.
//
// Allocation-free and exception-free per tick (add()); the constructor sizes everything.

#include <cstdint>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/control/config_error.hpp"
#include "gravcomp/workspace.hpp"

namespace gravcomp::control {

struct PayloadEstimatorConfig {
  double quiet_speed = 0.01;     ///< rad/s or m/s: every joint slower than this
  double quiet_rate = 0.01;      ///< rad/s: the base's rotation (the gyro) below this
  double settle_time = 0.5;      ///< s of quiet before a stretch's samples count
  double payload_max = 5.0;      ///< kg: 0 <= m <= this
  double payload_radius = 0.3;   ///< m: |c| <= this
  /// N m or N: the torque uncertainty of one stretch's mean beyond its own scatter (model error,
  /// friction, encoder counts), per joint; it sets sigma with the scatter.
  double torque_floor = 0.005;
  double gravity_change = 0.02;  ///< rad: a gravity turned further than this starts a new stretch
  double pose_change = 2e-3;     ///< rad or m: a joint moved further than this starts a new stretch
};

/// What the estimate knows now.
struct PayloadEstimate {
  double mass = 0.0;                              ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< m, from the tool point, in the last link's axes
  /// sigma of (m, c_x, c_y, c_z): kg, m; the prior's (infinity) for an undetermined component.
  Eigen::Vector4d sigma = Eigen::Vector4d::Constant(-1.0);
  /// Per component, as sigma: whether the stretches so far determine it.
  bool determined[4] = {false, false, false, false};
  /// The directions (last link's axes) along which the centre of mass is not seen and keeps the
  /// prior's component: how many, and the first (a unit vector; zero when there is none).
  int unseen_com_directions = 0;
  Eigen::Vector3d unseen_com = Eigen::Vector3d::Zero();
  int stretches = 0;                              ///< quiet stretches in it (the one going on included)
  bool within_limits = true;                      ///< -2 sigma <= m <= payload_max and |c| <= payload_radius
};

/// Whether the last quiet stretch agrees with the payload in use (set()).
enum class PayloadCheck { NoStretch, Agrees, Contradicts };

/// Keeps a reference to `chain`, which must outlive the estimator.
class PayloadEstimator {
 public:
  /// Throws ConfigError for a bad configuration (a non-positive or non-finite value).
  PayloadEstimator(const Chain<double, Dynamic>& chain, const PayloadEstimatorConfig& config);
  PayloadEstimator(const Chain<double, Dynamic>&& chain, const PayloadEstimatorConfig& config) = delete;

  /// One tick at time t (s): the joints, the gyro's rate (rad/s; NaN without a gyro: quiet), the
  /// apparent gravity g_B the model used, and the residual r = tau - G_model(q, g_B). A tick with a
  /// non-finite or mis-sized input ends the stretch and is otherwise ignored.
  void add(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot, double gyro_rate,
           const Eigen::Vector3d& gravity_base, const Eigen::Ref<const Eigen::VectorXd>& residual) noexcept;
  /// The estimate from every stretch so far (the prior where they say nothing).
  PayloadEstimate estimate() const noexcept;
  /// The payload in use: the prior of what follows, and what verify() checks. Clears the stretches.
  void set(double mass, const Eigen::Vector3d& com) noexcept;
  /// No payload, nothing seen.
  void reset() noexcept { set(0.0, Eigen::Vector3d::Zero()); }
  /// Whether the last quiet stretch (the one going on, or the last that ended) contradicts the
  /// payload in use: its residual further than 3 sigma from what that payload predicts on a joint.
  PayloadCheck verify() const noexcept;
  /// What a payload of `mass` at `com` (as estimate() gives them) needs from the joints at q in
  /// gravity g_B: Y'(q, g_B) (m, m c). False, and `torque` zero, for a bad input.
  bool torque(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity_base, double mass, const Eigen::Vector3d& com,
              Eigen::Ref<Eigen::VectorXd> torque) noexcept;
  /// Whether the latest tick was in a counted quiet stretch.
  bool quiet() const noexcept { return counting_; }
  /// Whether the latest tick was quiet but still within the settling time.
  bool settling() const noexcept { return quiet_since_ >= 0 && !counting_; }

 private:
  void endStretch() noexcept;
  bool regressorAt(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Vector3d& gravity_base) noexcept;
  void stretchMean(Eigen::Ref<Eigen::MatrixXd> y, Eigen::Ref<Eigen::VectorXd> r, Eigen::Ref<Eigen::VectorXd> variance) const noexcept;
  int fold(Eigen::Matrix4d& a, Eigen::Vector4d& b) const noexcept;
  void solve(const Eigen::Matrix4d& a, const Eigen::Vector4d& b, Eigen::Vector4d& phi, Eigen::Matrix4d& covariance,
             Eigen::Matrix4d& unseen) const noexcept;
  static void accumulate(const Eigen::MatrixXd& y, const Eigen::VectorXd& r, const Eigen::VectorXd& v, Eigen::Matrix4d& a, Eigen::Vector4d& b,
                         double& rr) noexcept;
  bool changedSinceEnded(const Eigen::MatrixXd& y, const Eigen::VectorXd& r, const Eigen::VectorXd& v) const noexcept;

  const Chain<double, Dynamic>& chain_;
  PayloadEstimatorConfig config_;
  Workspace<double, Dynamic> ws_;
  Eigen::MatrixXd regressor_;          // n x 4n, at regressor_q_ and regressor_g_ when regressor_valid_
  Eigen::VectorXd regressor_q_;
  Eigen::Vector3d regressor_g_ = Eigen::Vector3d::Zero();
  bool regressor_valid_ = false;
  Eigen::MatrixXd columns_;            // n x 4: Y'
  // Every ended stretch's mean, as normal equations in scaled units (m, m c / radius).
  Eigen::Matrix4d a_ = Eigen::Matrix4d::Zero();
  Eigen::Vector4d b_ = Eigen::Vector4d::Zero();
  double rr_ = 0.0;  // sum of r^2 / variance, for the misfit
  int ended_ = 0, rows_ = 0;
  // The stretch going on: its start, sums and the last ended one's mean.
  Eigen::VectorXd start_q_, sum_r_, sum_r2_, last_r_, last_variance_, recent_, reference_spread_;
  Eigen::MatrixXd sum_y_, last_y_;
  mutable Eigen::MatrixXd scratch_y_;  // estimate() and verify(): sized once
  mutable Eigen::VectorXd scratch_r_, scratch_v_;
  Eigen::Vector3d tool_point_ = Eigen::Vector3d::Zero();  // in the last link's own frame
  Eigen::Vector3d start_g_ = Eigen::Vector3d::Zero();
  double quiet_since_ = -1.0;
  long count_ = 0;
  bool counting_ = false, have_last_ = false;
  // The prior (the payload in use), scaled.
  Eigen::Vector4d prior_ = Eigen::Vector4d::Zero();
};

}  // namespace gravcomp::control
