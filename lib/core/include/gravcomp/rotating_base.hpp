#pragma once
// Exact hold torques on a base that rotates as well as translates (docs/design.md §2, thesis §7.1.1).
//
// With the arm still relative to its base (qdot = qddot = 0), each link j moves rigidly with the
// base, so its centre of mass r_j has the specific force
//   a_j = f_s + alpha x (r_j - s) + w x (w x (r_j - s))
// where f_s is the accelerometer's specific force at its position s, w the base's angular rate
// (gyro) and alpha its derivative. The torque that holds joint i is
//   tau_i = z_i . sum_{j>=i} [ (r_j - p_i) x m_j a_j + I_j alpha + w x (I_j w) ]      (revolute)
//   tau_i = z_i . sum_{j>=i} m_j a_j                                                  (prismatic)
// Same sign as compensation(): the actuator torque that holds. With w = alpha = 0 it equals
// compensation(q, -f_s). Computed as a recursive Newton-Euler pass with qdot = 0, in O(N).

#include <cmath>

#include <Eigen/Core>

#include "gravcomp/chain.hpp"
#include "gravcomp/workspace.hpp"

namespace gravcomp {

/// What the base's sensors say, all expressed in the base frame B.
template <typename Scalar>
struct BaseSensorReadings {
  Vector3<Scalar> specific_force = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(kStandardGravity));  ///< f_s, m/s^2
  Vector3<Scalar> sensor_position = Vector3<Scalar>::Zero();       ///< s, m: where f_s is measured
  Vector3<Scalar> angular_velocity = Vector3<Scalar>::Zero();      ///< w, rad/s
  Vector3<Scalar> angular_acceleration = Vector3<Scalar>::Zero();  ///< alpha, rad/s^2
};
template <typename Scalar>
using BaseMotionState [[deprecated("use BaseSensorReadings")]] = BaseSensorReadings<Scalar>;

/// The exact hold torque on a moving base. noexcept and allocation-free; zero tau and a status on
/// a size mismatch or a non-finite input.
template <typename Scalar, int N>
Status exactCompensation(const Chain<Scalar, N>& chain, Workspace<Scalar, N>& ws,
                         const typename Chain<Scalar, N>::ConstJointRef& q, const BaseSensorReadings<Scalar>& base,
                         typename Chain<Scalar, N>::JointRef tau) noexcept {
  if (!detail::sizesMatch(chain, ws, q.size(), tau.size())) {
    if (tau.size() == chain.size()) tau.setZero();
    return Status::SizeMismatch;
  }
  if (!q.allFinite() || !base.specific_force.allFinite() || !base.sensor_position.allFinite() ||
      !base.angular_velocity.allFinite() || !base.angular_acceleration.allFinite()) {
    tau.setZero();
    return Status::NonFiniteInput;
  }
  using Vec3 = Vector3<Scalar>;
  using Mat3 = Matrix3<Scalar>;
  // Forward: w, alpha and the specific force of each joint frame's origin, in that frame.
  // ws.specific_force_J[i] holds the origin's specific force.
  Vec3 w = base.angular_velocity, alpha = base.angular_acceleration;
  const Vec3 base_origin_offset = -base.sensor_position;
  Vec3 origin_force = base.specific_force + alpha.cross(base_origin_offset) + w.cross(w.cross(base_origin_offset));
  detail::cacheJoints(chain, ws, q);
  for (int i = 0; i < chain.size(); ++i) {
    const Mat3& rotation = ws.R_PJ[i];
    const Vec3& position = ws.p_PJo_P[i];
    origin_force += alpha.cross(position) + w.cross(w.cross(position));
    origin_force = rotation.transpose() * origin_force;
    w = rotation.transpose() * w;
    alpha = rotation.transpose() * alpha;
    ws.specific_force_J[i] = origin_force;
    ws.angular_velocity_J[i] = w;
    ws.angular_acceleration_J[i] = alpha;
  }
  // Backward: force F and moment N (about J_i's origin) that links i..n-1 need, in J_i.
  Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
  for (int i = chain.size() - 1; i >= 0; --i) {
    if (i + 1 < chain.size()) {
      force = ws.R_PJ[i + 1] * force;
      moment = ws.R_PJ[i + 1] * moment + ws.p_PJo_P[i + 1].cross(force);
    }
    const Vec3& wi = ws.angular_velocity_J[i];
    const Vec3& alphai = ws.angular_acceleration_J[i];
    const Vec3& com = chain.centerOfMass(i);
    const Mat3& inertia = chain.inertia(i);
    const Vec3 link_force =
        chain.mass(i) * (ws.specific_force_J[i] + alphai.cross(com) + wi.cross(wi.cross(com)));
    force += link_force;
    moment += com.cross(link_force) + inertia * alphai + wi.cross(inertia * wi);
    tau[i] = chain.jointType(i) == JointType::Revolute ? moment.z() : force.z();
  }
  return detail::checkResult(tau);
}

#define GRAVCOMP_EXTERN_ROTATING(N)                                                             \
  extern template Status exactCompensation<double, N>(                                         \
      const Chain<double, N>&, Workspace<double, N>&, const Chain<double, N>::ConstJointRef&,  \
      const BaseSensorReadings<double>&, Chain<double, N>::JointRef) noexcept;
GRAVCOMP_EXTERN_ROTATING(3)
GRAVCOMP_EXTERN_ROTATING(6)
GRAVCOMP_EXTERN_ROTATING(7)
GRAVCOMP_EXTERN_ROTATING(Dynamic)
#undef GRAVCOMP_EXTERN_ROTATING

}  // namespace gravcomp
