#pragma once
// Workspace<Scalar, N>: the scratch memory of the per-tick algorithms. Build one per chain at
// start-up (for Dynamic this is the only allocation); the algorithms then never allocate.

#include <cmath>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/fast_trig.hpp"
#include "gravcomp/types.hpp"

namespace gravcomp {

template <typename Scalar, int N>
struct Workspace {
  using Vec3 = Vector3<Scalar>;
  using Mat3 = Matrix3<Scalar>;

  Workspace() = default;  // for a fixed N; a Dynamic workspace needs its chain
  explicit Workspace(const Chain<Scalar, N>& chain) { resize(chain.size()); }

  void resize(int n) {
    n_ = n;
    detail::sizePerJoint<Scalar, N>(cos_q, n);
    detail::sizePerJoint<Scalar, N>(sin_q, n);
    detail::sizePerJoint<Scalar, N>(q, n);
    detail::sizePerJoint<Mat3, N>(R_PJ, n);
    detail::sizePerJoint<Vec3, N>(p_PJo_P, n);
    detail::sizePerJoint<Vec3, N>(g_J, n);
    detail::sizePerJoint<Vec3, N>(distal_moment_J, n);
    detail::sizePerJoint<Scalar, N>(distal_mass, n);
    detail::sizePerJoint<Vec3, N>(specific_force_J, n);
    detail::sizePerJoint<Mat3, N>(R_BJ, n);
    detail::sizePerJoint<Vec3, N>(p_BJo_B, n);
    detail::sizePerJoint<Vec3, N>(angular_velocity_J, n);
    detail::sizePerJoint<Vec3, N>(angular_acceleration_J, n);
  }
  int size() const noexcept { return N == Dynamic ? n_ : N; }

  // Filled by the algorithms; readable by the caller afterwards. Index i is joint/link i; frames
  // in the names (docs/design.md §2): B the base, J = J_i, P = its parent J_{i-1} (J_{-1} = B).
  detail::PerJoint<Scalar, N> cos_q{}, sin_q{}, q{};  ///< per joint: cos, sin (revolute), value
  detail::PerJoint<Mat3, N> R_PJ{};                    ///< J_i's axes in J_{i-1} at q_i
  detail::PerJoint<Vec3, N> p_PJo_P{};                 ///< J_i's origin from J_{i-1}'s, in J_{i-1}, at q_i (m)
  detail::PerJoint<Vec3, N> g_J{};                     ///< apparent gravity in J_i, after compensation()
  detail::PerJoint<Vec3, N> distal_moment_J{};         ///< first moment of links i..n-1 about J_i's origin, in J_i (kg m), after compensation()
  detail::PerJoint<Scalar, N> distal_mass{};           ///< mass of links i..n-1 (kg), after compensation()
  detail::PerJoint<Vec3, N> specific_force_J{};        ///< J_i origin's specific force in J_i, after exactCompensation()
  detail::PerJoint<Mat3, N> R_BJ{};                    ///< J_i's axes in B, after forwardKinematics()
  detail::PerJoint<Vec3, N> p_BJo_B{};                 ///< J_i's origin in B (m), after forwardKinematics()
  detail::PerJoint<Vec3, N> angular_velocity_J{}, angular_acceleration_J{};  ///< the base's w, alpha in J_i

 private:
  int n_ = N == Dynamic ? 0 : N;
};

namespace detail {
// Finite inputs can still overflow (e.g. gravity near DBL_MAX): never hand out inf or NaN as Ok.
template <typename Vector>
Status checkResult(Vector& tau) noexcept {
  if (tau.allFinite()) return Status::Ok;
  tau.setZero();
  return Status::NonFiniteResult;
}

template <typename Scalar, int N>
bool sizesMatch(const Chain<Scalar, N>& chain, const Workspace<Scalar, N>& ws, Eigen::Index a,
                Eigen::Index b) noexcept {
  return ws.size() == chain.size() && a == chain.size() && b == chain.size();
}

// Caches every joint's value, cosine and sine (revolute) and placement in its parent frame. No
// joint depends on another here, so the sines run a vector of joints at a time and all of it
// stays off the recursions' dependent chains.
template <typename Scalar, int N>
void cacheJoints(const Chain<Scalar, N>& chain, Workspace<Scalar, N>& ws,
                 const Eigen::Ref<const JointVector<Scalar, N>>& q) noexcept {
  const int n = chain.size();
  fastSinCos(q.data(), n, ws.sin_q.data(), ws.cos_q.data());
  for (int i = 0; i < n; ++i) {
    ws.q[i] = q[i];
    const Matrix3<Scalar>& fixed = chain.fixedRotation(i);
    Matrix3<Scalar>& rotation = ws.R_PJ[i];
    if (chain.jointType(i) == JointType::Revolute) {
      const Scalar c = ws.cos_q[i], s = ws.sin_q[i];
      rotation.col(0) = c * fixed.col(0) + s * fixed.col(1);
      rotation.col(1) = c * fixed.col(1) - s * fixed.col(0);
      rotation.col(2) = fixed.col(2);
      ws.p_PJo_P[i] = chain.fixedPosition(i);
    } else {
      ws.cos_q[i] = Scalar(1);
      ws.sin_q[i] = Scalar(0);
      rotation = fixed;
      ws.p_PJo_P[i] = chain.fixedPosition(i) + fixed.col(2) * q[i];
    }
  }
}
}  // namespace detail

}  // namespace gravcomp
