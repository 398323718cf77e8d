#pragma once
// Independent reference computations straight from a ChainSpec, for the tests. Nothing here calls
// the library's algorithms: plain 4x4 homogeneous transforms composed per the URDF semantics of
// JointSpec, Rodrigues' formula for the joint rotation, the potential energy, and the thesis's O(N^2)
// gravity torques (thesis §2.1: every distal COM transformed into every joint frame).
// Templated on the scalar so the finite-difference tests can run in long double.

#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "gravcomp/chain_spec.hpp"

namespace gravcomp_test {

template <typename T>
using Mat4 = Eigen::Matrix<T, 4, 4>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using VecX = Eigen::Matrix<T, Eigen::Dynamic, 1>;

template <typename T>
Mat4<T> homogeneous(const Mat3<T>& rotation, const Vec3<T>& position) {
  Mat4<T> x = Mat4<T>::Identity();
  x.template topLeftCorner<3, 3>() = rotation;
  x.template topRightCorner<3, 1>() = position;
  return x;
}

/// Rodrigues: rotation by angle about a unit axis.
template <typename T>
Mat3<T> rodrigues(const Vec3<T>& unit_axis, T angle) {
  Mat3<T> k;
  k << T(0), -unit_axis.z(), unit_axis.y(), unit_axis.z(), T(0), -unit_axis.x(), -unit_axis.y(), unit_axis.x(), T(0);
  return Mat3<T>::Identity() + std::sin(angle) * k + (T(1) - std::cos(angle)) * k * k;
}

template <typename T>
Vec3<T> unitAxis(const gravcomp::JointSpec& joint) {
  const Vec3<T> a = joint.axis.cast<T>();
  return a / a.norm();
}

/// X_parent_child(q) = [R, p] * Rot(axis, q)  or  [R, p] * Trans(axis * q).
template <typename T>
Mat4<T> jointTransform(const gravcomp::JointSpec& joint, T q) {
  const Mat4<T> placement = homogeneous<T>(joint.rotation.cast<T>(), joint.position.cast<T>());
  const Vec3<T> axis = unitAxis<T>(joint);
  Mat4<T> motion = Mat4<T>::Identity();
  if (joint.type == gravcomp::JointType::Revolute)
    motion.template topLeftCorner<3, 3>() = rodrigues<T>(axis, q);
  else
    motion.template topRightCorner<3, 1>() = axis * q;
  return placement * motion;
}

/// X_B_Li for every link.
template <typename T>
std::vector<Mat4<T>> linkTransforms(const gravcomp::ChainSpec& spec, const VecX<T>& q) {
  std::vector<Mat4<T>> x;
  Mat4<T> pose = Mat4<T>::Identity();
  for (std::size_t i = 0; i < spec.joints.size(); ++i) {
    pose = pose * jointTransform<T>(spec.joints[i], q[static_cast<Eigen::Index>(i)]);
    x.push_back(pose);
  }
  return x;
}

template <typename T>
Vec3<T> transformPoint(const Mat4<T>& x, const Vec3<T>& p) {
  return x.template topLeftCorner<3, 3>() * p + x.template topRightCorner<3, 1>();
}

/// COM of every link in B.
template <typename T>
std::vector<Vec3<T>> comPositions(const gravcomp::ChainSpec& spec, const VecX<T>& q) {
  const std::vector<Mat4<T>> x = linkTransforms<T>(spec, q);
  std::vector<Vec3<T>> r;
  for (std::size_t i = 0; i < x.size(); ++i) r.push_back(transformPoint<T>(x[i], spec.joints[i].link.com.cast<T>()));
  return r;
}

/// Tool point in B.
template <typename T>
Vec3<T> toolPoint(const gravcomp::ChainSpec& spec, const VecX<T>& q) {
  return transformPoint<T>(linkTransforms<T>(spec, q).back(), spec.tool_point.cast<T>());
}

/// V(q) = -sum_j m_j (g_B . r_j(q)): the potential of the apparent gravity field g_B (J).
template <typename T>
T potentialEnergy(const gravcomp::ChainSpec& spec, const VecX<T>& q, const Vec3<T>& gravity_base) {
  const std::vector<Vec3<T>> r = comPositions<T>(spec, q);
  T v = T(0);
  for (std::size_t j = 0; j < r.size(); ++j) v -= T(spec.joints[j].link.mass) * gravity_base.dot(r[j]);
  return v;
}

/// dV/dq by the fourth-order central difference (step h, rad or m).
template <typename T>
VecX<T> potentialGradient(const gravcomp::ChainSpec& spec, const VecX<T>& q, const Vec3<T>& gravity_base, T h) {
  VecX<T> gradient(q.size());
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    auto at = [&](T offset) {
      VecX<T> shifted = q;
      shifted[i] += offset;
      return potentialEnergy<T>(spec, shifted, gravity_base);
    };
    gradient[i] = (T(8) * (at(h) - at(-h)) - (at(T(2) * h) - at(T(-2) * h))) / (T(12) * h);
  }
  return gradient;
}

/// The thesis §2.1, literally: for each joint i transform every distal COM into link frame i, sum m_j C_j,
/// cross with the gravity in frame i and take the component along the joint axis (the frame's z
/// in the thesis's DH frames); prismatic: M_i g_i along the axis. Returns the compensation -tau_g.
template <typename T>
VecX<T> seedCompensation(const gravcomp::ChainSpec& spec, const VecX<T>& q, const Vec3<T>& gravity_base) {
  const std::vector<Mat4<T>> x = linkTransforms<T>(spec, q);
  const std::vector<Vec3<T>> r = comPositions<T>(spec, q);
  const std::size_t n = spec.joints.size();
  VecX<T> g_out(static_cast<Eigen::Index>(n));
  for (std::size_t i = 0; i < n; ++i) {
    const Mat3<T> rotation = x[i].template topLeftCorner<3, 3>();
    const Vec3<T> origin = x[i].template topRightCorner<3, 1>();
    const Vec3<T> g_i = rotation.transpose() * gravity_base;
    Vec3<T> first_moment = Vec3<T>::Zero();
    T mass = T(0);
    for (std::size_t j = i; j < n; ++j) {
      const Vec3<T> c_j_in_i = rotation.transpose() * (r[j] - origin);
      first_moment += T(spec.joints[j].link.mass) * c_j_in_i;
      mass += T(spec.joints[j].link.mass);
    }
    const Vec3<T> axis = unitAxis<T>(spec.joints[i]);
    const T load = spec.joints[i].type == gravcomp::JointType::Revolute ? axis.dot(first_moment.cross(g_i))
                                                                        : axis.dot(mass * g_i);
    g_out[static_cast<Eigen::Index>(i)] = -load;
  }
  return g_out;
}

}  // namespace gravcomp_test
