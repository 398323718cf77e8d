#pragma once
// The controller's payload term: an unknown tool estimated online (PayloadEstimator) and, once an
// estimate is trusted, added to the gravity terms through a ramp.
//
// Modes: off (no term); on (estimate, apply what passes); verify (estimate, apply nothing, and
// report whether the payload in use, the chain's own, still fits). An estimate passes when it is
// within the physical limits and its sigma within the thresholds; one that does not is reported
// and not applied. The applied payload moves toward the accepted one so that the term changes no
// faster than torque_rate on any joint: a new tool enters smoothly, never as a step.
//
// Allocation-free and exception-free per tick.

#include <cstdint>
#include <memory>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/control/payload_estimator.hpp"

namespace gravcomp::control {

struct PayloadTermConfig {
  enum class Mode { Off, On, Verify } mode = Mode::Off;
  PayloadEstimatorConfig estimator;
  double torque_rate = 1.0;      ///< N m/s or N/s per joint: the term's change with the estimate, at most
  double max_sigma_mass = 0.02;  ///< kg: an estimate less sure is not applied
  double max_sigma_com = 0.01;   ///< m: nor one with a determined centre-of-mass component less sure
};

/// What the status message's payload_state says.
enum class PayloadState : std::int8_t {
  None = 0,          ///< nothing estimated, nothing applied (or off)
  Estimating = 1,    ///< a quiet stretch is being measured, or the arm is not quiet
  Applied = 2,       ///< the applied payload is an accepted estimate (or on its way there)
  Rejected = 3,      ///< the latest estimate is beyond the limits or too unsure: not applied
  Contradicted = 4,  ///< verify: the last quiet stretch does not fit the payload in use
};
const char* payloadStateName(PayloadState state) noexcept;

/// Keeps a reference to `chain`, which must outlive it.
class PayloadTerm {
 public:
  /// Throws ConfigError for bad settings.
  PayloadTerm(const Chain<double, Dynamic>& chain, const PayloadTermConfig& config);
  PayloadTerm(const Chain<double, Dynamic>&& chain, const PayloadTermConfig& config) = delete;

  /// One tick at run time t: the joints the terms use, the gyro's rate (NaN: none), the apparent
  /// gravity g_B and level gravity, the PD term; adds the payload term to sg (level), dg and exact
  /// (with g_B; the payload's share of base accelerations is left out) at `at`.
  void tick(double t, const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& qdot, double gyro_rate,
            const Eigen::Vector3d& gravity_base, const Eigen::Vector3d& level, const Eigen::Ref<const Eigen::VectorXd>& pd,
            const Eigen::Ref<const Eigen::VectorXd>& at, Eigen::Ref<Eigen::VectorXd> sg, Eigen::Ref<Eigen::VectorXd> dg,
            Eigen::Ref<Eigen::VectorXd> exact) noexcept;

  bool enabled() const noexcept { return config_.mode != PayloadTermConfig::Mode::Off; }
  PayloadState state() const noexcept { return state_; }
  /// The payload applied now (on its way to the accepted one): kg, m from the tool point.
  double mass() const noexcept { return applied_mass_; }
  const Eigen::Vector3d& com() const noexcept { return applied_com_; }
  /// The latest estimate's sigma (m, c_x, c_y, c_z); -1 before any.
  const Eigen::Vector4d& sigma() const noexcept { return sigma_; }
  /// The latest estimate, whether applied or not.
  const PayloadEstimate& latest() const noexcept { return latest_; }
  /// The payload term of the last tick at g_B (joint space).
  const Eigen::VectorXd& term() const noexcept { return term_; }
  /// Starts over: nothing applied, nothing seen.
  void reset() noexcept;

 private:
  bool trusted(const PayloadEstimate& e) const noexcept;

  PayloadTermConfig config_;
  std::unique_ptr<PayloadEstimator> estimator_;
  Eigen::VectorXd term_, goal_term_, residual_, level_term_;
  double applied_mass_ = 0.0, goal_mass_ = 0.0, last_t_ = -1.0;
  Eigen::Vector3d applied_com_ = Eigen::Vector3d::Zero(), goal_com_ = Eigen::Vector3d::Zero();
  Eigen::Vector4d sigma_ = Eigen::Vector4d::Constant(-1.0);
  PayloadEstimate latest_;
  PayloadState state_ = PayloadState::None;
  bool have_goal_ = false;
};

}  // namespace gravcomp::control
