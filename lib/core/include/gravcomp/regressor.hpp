#pragma once
// The compensation as a linear function of the mass parameters (docs/design.md §8):
//   G(q, g_B) = Y(q, g_B) theta,
// theta = (m_j, m_j c_jx, m_j c_jy, m_j c_jz) for each link j, base to tip, with the first moment
// m_j c_j in link j's own frame (the URDF link frame, or DH frame j). Y is n x 4n; its row i is
// zero for every link before i (a joint carries only the links beyond it). Y is linear in g_B too:
// Y(q, g) = gx Y(q, e_x) + gy Y(q, e_y) + gz Y(q, e_z).

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/kinematics.hpp"
#include "gravcomp/workspace.hpp"

namespace gravcomp {

/// Mass parameters per link.
inline constexpr int kParametersPerLink = 4;

template <typename Scalar, int N>
using RegressorMatrix = Eigen::Matrix<Scalar, N, (N == Dynamic ? Dynamic : kParametersPerLink * N)>;
template <typename Scalar, int N>
using ParameterVector = Eigen::Matrix<Scalar, (N == Dynamic ? Dynamic : kParametersPerLink * N), 1>;

/// The chain's parameters as the compensation uses them: each link with its payload and its
/// folded bodies (at their current positions) as one rigid body. Y(q, g) * this = G(q, g).
template <typename Scalar, int N>
ParameterVector<Scalar, N> massParameters(const Chain<Scalar, N>& chain) {
  ParameterVector<Scalar, N> theta(kParametersPerLink * chain.size());
  for (int j = 0; j < chain.size(); ++j) {
    theta[kParametersPerLink * j] = chain.mass(j);
    theta.template segment<3>(kParametersPerLink * j + 1) = chain.linkRotation(j).transpose() * chain.firstMoment(j);
  }
  return theta;
}

/// Y(q, g_B), n x 4n, in O(n^2). noexcept and allocation-free; Y must already be n x 4n. On a size
/// mismatch or a non-finite input, Y (if it has the right size) is zeroed and the status says why.
template <typename Scalar, int N, typename Derived>
Status gravityRegressor(const Chain<Scalar, N>& chain, Workspace<Scalar, N>& ws,
                        const typename Chain<Scalar, N>::ConstJointRef& q,
                        const typename Chain<Scalar, N>::Vec3& gravity_base,
                        Eigen::MatrixBase<Derived> const& regressor_out) noexcept {
  auto& y = const_cast<Eigen::MatrixBase<Derived>&>(regressor_out);  // Eigen's writable-expression idiom
  const int n = chain.size();
  const bool shaped = y.rows() == n && y.cols() == kParametersPerLink * n;
  if (!shaped || ws.size() != n || q.size() != n) {
    if (shaped) y.setZero();
    return Status::SizeMismatch;
  }
  if (!gravity_base.allFinite() || forwardKinematics(chain, ws, q) != Status::Ok) {
    y.setZero();
    return Status::NonFiniteInput;
  }
  y.setZero();
  using Vec3 = Vector3<Scalar>;
  for (int i = 0; i < n; ++i) {
    const Vec3 axis = ws.R_BJ[i].col(2);
    if (chain.jointType(i) == JointType::Prismatic) {
      // G_i = -axis . (M_i g): every distal mass, no first moment.
      const Scalar per_kg = -axis.dot(gravity_base);
      for (int j = i; j < n; ++j) y(i, kParametersPerLink * j) = per_kg;
      continue;
    }
    // G_i = -H_i . (g x axis), H_i the distal first moment about joint i's origin, in B.
    const Vec3 lever = gravity_base.cross(axis);
    for (int j = i; j < n; ++j) {
      y(i, kParametersPerLink * j) = -(ws.p_BJo_B[j] - ws.p_BJo_B[i]).dot(lever);
      const Vec3 per_moment = -(ws.R_BJ[j] * chain.linkRotation(j)).transpose() * lever;
      y.template block<1, 3>(i, kParametersPerLink * j + 1) = per_moment.transpose();
    }
  }
  if (!y.allFinite()) {
    y.setZero();
    return Status::NonFiniteResult;
  }
  return Status::Ok;
}

}  // namespace gravcomp
