#pragma once
// Gravity compensation G(q, g_B) in O(N) (thesis §2.1, docs/design.md §2).
//
// Sign conventions, used everywhere in gravcomp:
//  * g_B is the APPARENT gravity in the base frame B, m/s^2: what a plumb line feels. On a level,
//    resting base with z up, g_B = (0, 0, -9.81). An accelerometer reads the specific force
//    f = a - g, so g_B = R_BS * (-f_S) (see sensor.hpp).
//  * The output G is the COMPENSATION: the joint torque (N m, revolute) or force (N, prismatic) the
//    actuator must apply, in the joint's positive sense, to hold the pose against g_B. It is the
//    opposite of the gravity load: G_i = -z_i . (h_i x g_i) (revolute), G_i = -z_i . (M_i g_i)
//    (prismatic), with h_i the first moment of the links distal to joint i about its axis.
//  * Exact for a base that translates with any acceleration (g_B = -f); not for a rotating base.

#include <cmath>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/workspace.hpp"

namespace gravcomp {

/// tau = G(q, g_B). noexcept and allocation-free. On a size mismatch or a non-finite input, tau
/// (if it has the right size) is zeroed and the status says why.
template <typename Scalar, int N>
Status compensation(const Chain<Scalar, N>& chain, Workspace<Scalar, N>& ws,
                    const typename Chain<Scalar, N>::ConstJointRef& q,
                    const typename Chain<Scalar, N>::Vec3& gravity_base,
                    typename Chain<Scalar, N>::JointRef tau) noexcept;

/// The same, from link poses the caller already has (thesis §2.4): poses[i] = X_B_Li, the pose of
/// link i's own frame (URDF link frame, or DH frame i) in the base frame.
template <typename Scalar, int N>
Status compensationFromPoses(const Chain<Scalar, N>& chain,
                             const detail::PerJoint<typename Chain<Scalar, N>::Isometry, N>& poses,
                             const typename Chain<Scalar, N>::Vec3& gravity_base,
                             typename Chain<Scalar, N>::JointRef tau) noexcept;

/// Convenience for scripts and tests: no workspace to keep. Allocation-free for a fixed N only
/// (for Dynamic it builds a workspace and the result on the heap). On a bad input (a NaN, a wrong
/// size) the torques are zero; call the workspace form to see the status.
template <typename Scalar, int N>
JointVector<Scalar, N> compensation(const Chain<Scalar, N>& chain,
                                    const typename Chain<Scalar, N>::ConstJointRef& q,
                                    const typename Chain<Scalar, N>::Vec3& gravity_base) {
  Workspace<Scalar, N> ws(chain);
  JointVector<Scalar, N> tau = JointVector<Scalar, N>::Zero(chain.size());
  if (compensation(chain, ws, q, gravity_base, tau) != Status::Ok) tau.setZero();
  return tau;
}

// ------------------------------------------------------------------------------------------------

template <typename Scalar, int N>
Status compensation(const Chain<Scalar, N>& chain, Workspace<Scalar, N>& ws,
                    const typename Chain<Scalar, N>::ConstJointRef& q,
                    const typename Chain<Scalar, N>::Vec3& gravity_base,
                    typename Chain<Scalar, N>::JointRef tau) noexcept {
  if (!detail::sizesMatch(chain, ws, q.size(), tau.size())) {
    if (tau.size() == chain.size()) tau.setZero();
    return Status::SizeMismatch;
  }
  if (!q.allFinite() || !gravity_base.allFinite()) {
    tau.setZero();
    return Status::NonFiniteInput;
  }
  detail::cacheJoints(chain, ws, q);
  // Two recursions that do not depend on each other, run side by side so that the CPU overlaps
  // their dependent chains: forward, the apparent gravity g_k in each joint frame; backward, the
  // mass and first moment h_j of the links distal to joint j, in J_j.
  const int n = chain.size();
  Vector3<Scalar> g = gravity_base, h = Vector3<Scalar>::Zero();
  Scalar mass = Scalar(0);
  Vector3<Scalar> turned;
  for (int k = 0; k < n; ++k) {
    turned.noalias() = ws.R_PJ[k].transpose() * g;
    g = turned;
    ws.g_J[k] = g;
    const int j = n - 1 - k;
    if (j + 1 < n) h = ws.R_PJ[j + 1] * h + mass * ws.p_PJo_P[j + 1];
    h += chain.firstMoment(j);
    mass += chain.mass(j);
    ws.distal_moment_J[j] = h;
    ws.distal_mass[j] = mass;
  }
  for (int i = 0; i < n; ++i) {
    const Vector3<Scalar>& gi = ws.g_J[i];
    const Vector3<Scalar>& hi = ws.distal_moment_J[i];
    const Scalar load = chain.jointType(i) == JointType::Revolute ? hi.x() * gi.y() - hi.y() * gi.x()
                                                                 : ws.distal_mass[i] * gi.z();
    tau[i] = -load;
  }
  return detail::checkResult(tau);
}

template <typename Scalar, int N>
Status compensationFromPoses(const Chain<Scalar, N>& chain,
                             const detail::PerJoint<typename Chain<Scalar, N>::Isometry, N>& poses,
                             const typename Chain<Scalar, N>::Vec3& gravity_base,
                             typename Chain<Scalar, N>::JointRef tau) noexcept {
  const int n = chain.size();
  if (static_cast<int>(poses.size()) != n || tau.size() != n) {
    if (tau.size() == n) tau.setZero();
    return Status::SizeMismatch;
  }
  bool finite = gravity_base.allFinite();
  for (int i = 0; i < n; ++i) finite = finite && poses[i].matrix().allFinite();
  if (!finite) {
    tau.setZero();
    return Status::NonFiniteInput;
  }
  // Everything in the base frame: H = sum m_j r_j and M = sum m_j over the distal links.
  Vector3<Scalar> first_moment = Vector3<Scalar>::Zero();
  Scalar distal_mass = Scalar(0);
  for (int i = n - 1; i >= 0; --i) {
    const Matrix3<Scalar> rotation_joint = poses[i].linear() * chain.linkRotation(i).transpose();
    const Vector3<Scalar>& origin = poses[i].translation();
    first_moment += rotation_joint * chain.firstMoment(i) + chain.mass(i) * origin;
    distal_mass += chain.mass(i);
    const Vector3<Scalar> axis = rotation_joint.col(2);
    const Scalar load = chain.jointType(i) == JointType::Revolute
                            ? axis.dot((first_moment - distal_mass * origin).cross(gravity_base))
                            : distal_mass * axis.dot(gravity_base);
    tau[i] = -load;
  }
  return detail::checkResult(tau);
}

#define GRAVCOMP_EXTERN_COMPENSATION(N)                                                           \
  extern template Status compensation<double, N>(                                                \
      const Chain<double, N>&, Workspace<double, N>&, const Chain<double, N>::ConstJointRef&,     \
      const Chain<double, N>::Vec3&, Chain<double, N>::JointRef) noexcept;                        \
  extern template Status compensationFromPoses<double, N>(                                       \
      const Chain<double, N>&, const detail::PerJoint<Chain<double, N>::Isometry, N>&,            \
      const Chain<double, N>::Vec3&, Chain<double, N>::JointRef) noexcept;
GRAVCOMP_EXTERN_COMPENSATION(3)
GRAVCOMP_EXTERN_COMPENSATION(6)
GRAVCOMP_EXTERN_COMPENSATION(7)
GRAVCOMP_EXTERN_COMPENSATION(Dynamic)
#undef GRAVCOMP_EXTERN_COMPENSATION

}  // namespace gravcomp
