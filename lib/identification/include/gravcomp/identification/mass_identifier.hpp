#pragma once
// MassIdentifier<N>: the masses and first moments of a chain's links (and optionally a torque
// offset per joint) from static holds: poses the arm held still, the torque that held each one
// and the apparent gravity in the base frame at the time (docs/design.md §8).
//
// addHold() rotates a hold's rows into a fixed-size orthogonal factor (normal_equations.hpp):
// noexcept, and allocation-free after construction, so a controller can keep refining online
// (after a tool change, say). A hold added a million times weighs a million, and reads as the
// same rank as once. solve() may
// allocate; call it off the control thread. The chain is held by reference: its folded joints
// may move between holds (their bodies are known, and subtracted); its payloads belong to the
// links being identified. The chain must outlive the identifier; a temporary chain is refused at
// compile time.

#include <cmath>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/identification/normal_equations.hpp"
#include "gravcomp/identification/result.hpp"
#include "gravcomp/regressor.hpp"
#include "gravcomp/workspace.hpp"

namespace gravcomp::identification {

/// m: the length that makes masses comparable with first moments, the chain's reach (joint to
/// joint, plus the tool point), at least 0.1 m.
template <int N>
double lengthScale(const Chain<double, N>& chain) {
  double reach = chain.toolPointJoint().norm();
  for (int i = 1; i < chain.size(); ++i) reach += chain.fixedPosition(i).norm();
  return std::isfinite(reach) ? std::max(reach, 0.1) : 1.0;
}

template <int N>
class MassIdentifier {
 public:
  static constexpr int kParameters = N == Dynamic ? Dynamic : (kParametersPerLink + 1) * N;
  using Matrix = Eigen::Matrix<double, kParameters, kParameters>;
  using RowMajorMatrix = Eigen::Matrix<double, kParameters, kParameters, Eigen::RowMajor>;  // rows rotated whole
  using Vector = Eigen::Matrix<double, kParameters, 1>;
  using ConstJointRef = typename Chain<double, N>::ConstJointRef;

  /// The nominal model is the chain's links with their payloads, as they are now.
  explicit MassIdentifier(const Chain<double, N>& chain, const Settings& settings = {})
      : chain_(chain), settings_(settings), ws_(chain) {
    const int n = chain.size(), p = (kParametersPerLink + 1) * n;
    regressor_.resize(n, kParametersPerLink * n);
    folded_.resize(kParametersPerLink * n);
    tau_.resize(n);
    row_.resize(p);
    for (Part* part : {&level_, &tilted_}) {
      part->r.setZero(p, p);
      part->z.setZero(p);
    }
    nominal_.setZero(p);
    for (int j = 0; j < n; ++j) {
      nominal_[kParametersPerLink * j] = chain.linkMass(j) + chain.payloadMass(j);
      const Vector3<double> moment = chain.linkMass(j) * chain.linkCom(j) + chain.payloadMass(j) * chain.payloadCom(j);
      nominal_.template segment<3>(kParametersPerLink * j + 1) = chain.linkRotation(j).transpose() * moment;
    }
  }
  explicit MassIdentifier(const Chain<double, N>&& chain, const Settings& settings = {}) = delete;

  /// The largest torque and regressor entry a hold may have: their squares summed over many holds
  /// (inside the factor's rotations) must not overflow.
  static constexpr double kLargestValue = 1e100;

  /// Adds one hold: joint positions, the apparent gravity in B (m/s^2) and the torques that held
  /// the pose (the compensation's sign convention). SizeMismatch, NonFiniteInput, or BadValue (a
  /// torque or a regressor entry beyond kLargestValue): not added.
  Status addHold(const ConstJointRef& q, const Vector3<double>& gravity_base, const ConstJointRef& tau) noexcept {
    const int n = chain_.size();
    if (q.size() != n || tau.size() != n) return Status::SizeMismatch;
    if (!tau.allFinite()) return Status::NonFiniteInput;
    const Status status = gravityRegressor(chain_, ws_, q, gravity_base, regressor_);
    if (status != Status::Ok) return status;
    return accumulate(gravity_base, tau);
  }

  /// The same with the hold's regressor Y(q, g_B) already computed (n x 4n), e.g. many holds'
  /// at once by regressorBatch(); the chain's folded joints must be where they were for the hold.
  Status addHoldWithRegressor(const Eigen::Ref<const Eigen::MatrixXd>& regressor, const Vector3<double>& gravity_base,
                              const ConstJointRef& tau) noexcept {
    const int n = chain_.size();
    if (regressor.rows() != n || regressor.cols() != kParametersPerLink * n || tau.size() != n) return Status::SizeMismatch;
    if (!tau.allFinite() || !regressor.allFinite() || !gravity_base.allFinite()) return Status::NonFiniteInput;
    regressor_ = regressor;
    return accumulate(gravity_base, tau);
  }

  /// Forgets every hold (after a tool change, say); the nominal model stays.
  void reset() noexcept {
    for (Part* part : {&level_, &tilted_}) {
      part->r.setZero();
      part->z.setZero();
      part->residual_square = 0.0;
      part->holds = 0;
    }
  }

  int holdCount() const noexcept { return level_.holds + tilted_.holds; }
  int tiltedHoldCount() const noexcept { return tilted_.holds; }
  const Vector& nominal() const noexcept { return nominal_; }

  /// The identification from the holds so far. May allocate.
  Result solve() const {
    ProblemDescription problem;
    problem.links = chain_.size();
    problem.link_names = chain_.linkNames();
    problem.joint_names = chain_.jointNames();
    problem.nominal = nominal_;
    problem.length_scale = lengthScale(chain_);
    return identification::solve(dynamic(level_), dynamic(tilted_), problem, settings_);
  }

 private:
  // Folds the hold whose regressor is in regressor_ into the factor.
  Status accumulate(const Vector3<double>& gravity_base, const ConstJointRef& tau) noexcept {
    const int n = chain_.size();
    if (!(tau.cwiseAbs().maxCoeff() <= kLargestValue) || !(regressor_.cwiseAbs().maxCoeff() <= kLargestValue)) return Status::BadValue;
    // The folded bodies are known: their load comes off the measured torque.
    for (int j = 0; j < n; ++j) {
      folded_[kParametersPerLink * j] = chain_.mass(j) - nominal_[kParametersPerLink * j];
      folded_.template segment<3>(kParametersPerLink * j + 1) =
          chain_.linkRotation(j).transpose() * chain_.firstMoment(j) - nominal_.template segment<3>(kParametersPerLink * j + 1);
    }
    tau_.noalias() = tau - regressor_ * folded_;
    const double tilt = std::atan2(std::hypot(gravity_base.x(), gravity_base.y()), -gravity_base.z());
    Part& part = tilt > settings_.tilt_threshold ? tilted_ : level_;
    const int per_link = kParametersPerLink * n;
    // Row by row: y = [Y_i, e_i] (the unit entry only with offsets), rotated into the factor.
    for (int i = 0; i < n; ++i) {
      row_.head(per_link) = regressor_.row(i).transpose();
      row_.tail(n).setZero();
      if (settings_.offsets) row_[per_link + i] = 1.0;
      foldRow(part.r, part.z, part.residual_square, row_, tau_[i]);
    }
    part.holds += 1;
    return Status::Ok;
  }


  struct Part {
    RowMajorMatrix r;
    Vector z;
    double residual_square = 0.0;
    int holds = 0;
  };
  LeastSquaresFactor dynamic(const Part& part) const {
    LeastSquaresFactor out;
    out.r = part.r;
    out.z = part.z;
    out.residual_square = part.residual_square;
    out.holds = part.holds;
    out.rows = part.holds * chain_.size();
    return out;
  }

  const Chain<double, N>& chain_;
  Settings settings_;
  Workspace<double, N> ws_;
  RegressorMatrix<double, N> regressor_;
  ParameterVector<double, N> folded_;
  JointVector<double, N> tau_;
  Vector row_;
  Part level_, tilted_;
  Vector nominal_;
};

}  // namespace gravcomp::identification
