#pragma once
// From an accelerometer reading to the apparent gravity the compensation needs (docs/design.md §2).
//
// An accelerometer measures the specific force f = a - g (m/s^2): at rest on a level table it
// reads about +9.81 *up*. The apparent gravity is its opposite, g_app = -f, and in the base frame
//   g_B = R_BS * (-f_S)
// with R_BS the sensor's mounting rotation (sensor axes expressed in B).
//  * SG ("static gravity"): assume the base level and at rest, g_B = (0, 0, -g0); the thesis used
//    g0 = 9.8, the default here is standard gravity 9.81.
//  * DG ("dynamic gravity"): use the sensor, g_B = R_BS * (-f_S). Exact for a translating base.

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gravcomp/types.hpp"

namespace gravcomp {

/// SG: apparent gravity of a level base at rest, z up (m/s^2).
template <typename Scalar = double>
Vector3<Scalar> levelGravity(Scalar magnitude = Scalar(kStandardGravity)) noexcept {
  return Vector3<Scalar>(Scalar(0), Scalar(0), -magnitude);
}

/// DG: apparent gravity in B from a specific-force reading in the sensor frame S (m/s^2).
template <typename Scalar>
Vector3<Scalar> apparentGravity(const Vector3<Scalar>& specific_force_sensor,
                                const Matrix3<Scalar>& rotation_base_sensor) noexcept {
  return rotation_base_sensor * (-specific_force_sensor);
}

/// URDF roll-pitch-yaw (rad): R = Rz(yaw) * Ry(pitch) * Rx(roll), fixed-axis x, then y, then z.
template <typename Scalar>
Matrix3<Scalar> rotationFromRpy(Scalar roll, Scalar pitch, Scalar yaw) noexcept {
  using Angle = Eigen::AngleAxis<Scalar>;
  return (Angle(yaw, Vector3<Scalar>::UnitZ()) * Angle(pitch, Vector3<Scalar>::UnitY()) *
          Angle(roll, Vector3<Scalar>::UnitX()))
      .toRotationMatrix();
}

/// The inverse of rotationFromRpy: (roll, pitch, yaw) with pitch in [-pi/2, pi/2]; at pitch +-pi/2
/// (where only roll -+ yaw is defined) roll is 0.
template <typename Scalar>
Vector3<Scalar> rpyFromRotation(const Matrix3<Scalar>& r) noexcept {
  using std::atan2;
  using std::sqrt;
  const Scalar cos_pitch = sqrt(r(0, 0) * r(0, 0) + r(1, 0) * r(1, 0));
  const Scalar pitch = atan2(-r(2, 0), cos_pitch);
  if (cos_pitch < Scalar(1e-12)) return Vector3<Scalar>(Scalar(0), pitch, atan2(-r(0, 1), r(1, 1)));
  return Vector3<Scalar>(atan2(r(2, 1), r(2, 2)), pitch, atan2(r(1, 0), r(0, 0)));
}

/// True when a specific-force reading can be used: finite and, on every axis, inside the sensor's
/// range (m/s^2, e.g. 2 g for a BMA180 at +-2 g). A reading at the range is saturated (the sensor
/// clips there), so it is not usable either. A controller should reject anything else.
template <typename Scalar>
bool plausibleSpecificForce(const Vector3<Scalar>& specific_force, Scalar range) noexcept {
  if (!specific_force.allFinite()) return false;
  return (specific_force.array().abs() < range).all();
}

}  // namespace gravcomp
