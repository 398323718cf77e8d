#pragma once
// Joint <-> motor mapping through a general linear transmission (gears, capstans, cable coupling).
//
// Motor positions m = T q. By virtual work (tau_motor . dm = tau_joint . dq for every dq):
//   tau_joint = T^T tau_motor,   tau_motor = T^-T tau_joint.
// A diagonal T is a plain gear ratio per joint; off-diagonal terms are cable coupling.

#include <Eigen/Core>
#include <Eigen/LU>
#include <string>

#include "gravcomp/types.hpp"

namespace gravcomp {

template <typename Scalar, int N>
class LinearTransmission {
 public:
  using Matrix = Eigen::Matrix<Scalar, N, N>;
  using JointVec = JointVector<Scalar, N>;

  /// joint_to_motor is T (motor units per joint unit). Throws ModelError when T is not square,
  /// holds a non-finite number or is singular.
  explicit LinearTransmission(const Matrix& joint_to_motor);

  const Matrix& jointToMotor() const noexcept { return t_; }
  int size() const noexcept { return static_cast<int>(t_.rows()); }

  /// m = T q.
  Status motorPositions(const Eigen::Ref<const JointVec>& q, Eigen::Ref<JointVec> m) const noexcept {
    return apply(t_, q, m);
  }
  /// q = T^-1 m.
  Status jointPositions(const Eigen::Ref<const JointVec>& m, Eigen::Ref<JointVec> q) const noexcept {
    return apply(t_inverse_, m, q);
  }
  /// tau_motor = T^-T tau_joint.
  Status motorTorques(const Eigen::Ref<const JointVec>& tau_joint, Eigen::Ref<JointVec> tau_motor) const noexcept {
    return apply(t_inverse_transpose_, tau_joint, tau_motor);
  }
  /// tau_joint = T^T tau_motor.
  Status jointTorques(const Eigen::Ref<const JointVec>& tau_motor, Eigen::Ref<JointVec> tau_joint) const noexcept {
    return apply(t_transpose_, tau_motor, tau_joint);
  }

 private:
  static Status apply(const Matrix& map, const Eigen::Ref<const JointVec>& in, Eigen::Ref<JointVec> out) noexcept {
    if (in.size() != map.cols() || out.size() != map.rows()) return Status::SizeMismatch;
    if (!in.allFinite()) {
      out.setZero();
      return Status::NonFiniteInput;
    }
    for (Eigen::Index r = 0; r < map.rows(); ++r) out[r] = map.row(r).dot(in);
    return Status::Ok;
  }

  Matrix t_, t_transpose_, t_inverse_, t_inverse_transpose_;
};

template <typename Scalar, int N>
LinearTransmission<Scalar, N>::LinearTransmission(const Matrix& joint_to_motor) : t_(joint_to_motor) {
  if (t_.rows() != t_.cols() || t_.rows() == 0)
    throw ModelError("transmission matrix must be square and non-empty, got " + std::to_string(t_.rows()) +
                     " x " + std::to_string(t_.cols()));
  if (!t_.allFinite()) throw ModelError("transmission matrix holds a non-finite number");
  Eigen::FullPivLU<Eigen::Matrix<Scalar, N, N>> lu(t_);
  if (!lu.isInvertible()) throw ModelError("transmission matrix is singular: no motor maps to some joint");
  t_transpose_ = t_.transpose();
  t_inverse_ = lu.inverse();
  t_inverse_transpose_ = t_inverse_.transpose();
}

}  // namespace gravcomp
