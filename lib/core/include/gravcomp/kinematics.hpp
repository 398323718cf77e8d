#pragma once
// Forward kinematics a controller can reuse: link poses, the tool point and its Jacobian, all in
// the base frame B. Call forwardKinematics() once per tick, then read what you need.

#include <cmath>
#include <limits>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gravcomp/chain.hpp"
#include "gravcomp/workspace.hpp"

namespace gravcomp {

/// Fills ws.R_BJ / ws.p_BJo_B with the joint frames' poses in B (and the cos/sin cache).
template <typename Scalar, int N>
Status forwardKinematics(const Chain<Scalar, N>& chain, Workspace<Scalar, N>& ws,
                         const typename Chain<Scalar, N>::ConstJointRef& q) noexcept {
  if (!detail::sizesMatch(chain, ws, q.size(), q.size())) return Status::SizeMismatch;
  if (!q.allFinite()) return Status::NonFiniteInput;
  detail::cacheJoints(chain, ws, q);
  Matrix3<Scalar> R_BP = Matrix3<Scalar>::Identity();
  Vector3<Scalar> p_BPo_B = Vector3<Scalar>::Zero();
  for (int i = 0; i < chain.size(); ++i) {
    ws.p_BJo_B[i] = p_BPo_B + R_BP * ws.p_PJo_P[i];
    ws.R_BJ[i] = R_BP * ws.R_PJ[i];
    R_BP = ws.R_BJ[i];
    p_BPo_B = ws.p_BJo_B[i];
  }
  return Status::Ok;
}

/// X_B_Li: link i's own frame (URDF link frame / DH frame i) in B. Needs forwardKinematics().
/// All NaN for an index outside 0..n-1 or a workspace of another chain's size.
template <typename Scalar, int N>
typename Chain<Scalar, N>::Isometry linkPose(const Chain<Scalar, N>& chain,
                                             const Workspace<Scalar, N>& ws, int i) noexcept {
  using Isometry = typename Chain<Scalar, N>::Isometry;
  if (i < 0 || i >= chain.size() || ws.size() != chain.size()) {
    Isometry nan;
    nan.matrix().setConstant(std::numeric_limits<Scalar>::quiet_NaN());
    return nan;
  }
  Isometry pose = Isometry::Identity();
  pose.linear() = ws.R_BJ[i] * chain.linkRotation(i);
  pose.translation() = ws.p_BJo_B[i];
  return pose;
}

/// All link poses, e.g. for compensationFromPoses(). Needs forwardKinematics(); for Dynamic,
/// `poses` must already hold n entries (SizeMismatch otherwise, poses untouched).
template <typename Scalar, int N>
Status linkPoses(const Chain<Scalar, N>& chain, const Workspace<Scalar, N>& ws,
                 detail::PerJoint<typename Chain<Scalar, N>::Isometry, N>& poses) noexcept {
  if (static_cast<int>(poses.size()) != chain.size() || ws.size() != chain.size()) return Status::SizeMismatch;
  for (int i = 0; i < chain.size(); ++i) poses[i] = linkPose(chain, ws, i);
  return Status::Ok;
}

/// The tool point in B (m). Needs forwardKinematics(). All NaN for a workspace of another chain's size.
template <typename Scalar, int N>
Vector3<Scalar> toolPosition(const Chain<Scalar, N>& chain, const Workspace<Scalar, N>& ws) noexcept {
  if (ws.size() != chain.size()) return Vector3<Scalar>::Constant(std::numeric_limits<Scalar>::quiet_NaN());
  const int last = chain.size() - 1;
  return ws.p_BJo_B[last] + ws.R_BJ[last] * chain.toolPointJoint();
}

/// Geometric Jacobian of the tool point in B: rows 0-2 linear velocity (m/s per rad/s or m/s),
/// rows 3-5 angular velocity. Needs forwardKinematics(); jacobian must be 6 x n. SizeMismatch for
/// another width (jacobian untouched) or a workspace of another chain's size (jacobian zeroed, as
/// every status-returning function does; linkPose() and toolPosition() have no status, so NaN).
template <typename Scalar, int N>
Status toolJacobian(const Chain<Scalar, N>& chain, const Workspace<Scalar, N>& ws,
                    typename Chain<Scalar, N>::Jacobian& jacobian) noexcept {
  if (jacobian.cols() != chain.size()) return Status::SizeMismatch;
  if (ws.size() != chain.size()) {
    jacobian.setZero();
    return Status::SizeMismatch;
  }
  const Vector3<Scalar> tool = toolPosition(chain, ws);
  for (int i = 0; i < chain.size(); ++i) {
    const Vector3<Scalar> axis = ws.R_BJ[i].col(2);
    if (chain.jointType(i) == JointType::Revolute) {
      jacobian.template block<3, 1>(0, i) = axis.cross(tool - ws.p_BJo_B[i]);
      jacobian.template block<3, 1>(3, i) = axis;
    } else {
      jacobian.template block<3, 1>(0, i) = axis;
      jacobian.template block<3, 1>(3, i).setZero();
    }
  }
  return Status::Ok;
}

#define GRAVCOMP_EXTERN_KINEMATICS(N)                                                              \
  extern template Status forwardKinematics<double, N>(                                            \
      const Chain<double, N>&, Workspace<double, N>&, const Chain<double, N>::ConstJointRef&) noexcept; \
  extern template Status toolJacobian<double, N>(const Chain<double, N>&, const Workspace<double, N>&, \
                                                 Chain<double, N>::Jacobian&) noexcept;
GRAVCOMP_EXTERN_KINEMATICS(3)
GRAVCOMP_EXTERN_KINEMATICS(6)
GRAVCOMP_EXTERN_KINEMATICS(7)
GRAVCOMP_EXTERN_KINEMATICS(Dynamic)
#undef GRAVCOMP_EXTERN_KINEMATICS

}  // namespace gravcomp
