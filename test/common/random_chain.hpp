#pragma once
// Seeded random serial chains for the randomized tests.
//
// The generator draws from std::mt19937_64 (whose output the standard fixes) and maps it to doubles
// by hand, so a seed gives the same chain with every standard library. Chains mix revolute and
// prismatic joints, random placements (uniform random unit quaternions), random non-normalized axes
// (some exactly along a coordinate axis, to reach the special cases of the axis-to-z rotation),
// masses in [0.1, 5] kg, some massless links, random COMs and full physical inertias
// R diag(a, b, c) R^T whose principal moments satisfy the triangle inequality.

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "gravcomp/chain_spec.hpp"

namespace gravcomp_test {

struct RandomChainOptions {
  double prismatic_fraction = 0.3;        ///< probability that a joint is prismatic
  double massless_fraction = 0.15;        ///< probability that a link has no mass
  double coordinate_axis_fraction = 0.25; ///< probability of an exact +-x, +-y, +-z axis (scaled)
  double limited_fraction = 0.5;          ///< probability that a joint has finite limits
  double position_range = 0.4;            ///< m, joint origins in [-r, r]^3 of the parent frame
  double com_range = 0.3;                 ///< m, COMs in [-r, r]^3 of the link frame
  double tool_range = 0.2;                ///< m, tool point in [-r, r]^3 of the last link frame
};

class RandomChainGenerator {
 public:
  explicit RandomChainGenerator(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  bool chance(double probability) { return uniform() < probability; }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }  ///< in [lo, hi]
  /// Standard normal (Box-Muller).
  double normal() {
    const double u1 = 1.0 - uniform();  // in (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

  Eigen::Vector3d vector(double range) {
    return Eigen::Vector3d(uniform(-range, range), uniform(-range, range), uniform(-range, range));
  }
  /// A uniformly distributed unit vector.
  Eigen::Vector3d direction() {
    Eigen::Vector3d v;
    do v = Eigen::Vector3d(normal(), normal(), normal());
    while (v.norm() < 1e-6);
    return v.normalized();
  }
  /// A uniformly distributed rotation (from a random unit quaternion).
  Eigen::Matrix3d rotation() {
    Eigen::Vector4d v;
    do v = Eigen::Vector4d(normal(), normal(), normal(), normal());
    while (v.norm() < 1e-6);
    v.normalize();
    return Eigen::Quaterniond(v[0], v[1], v[2], v[3]).toRotationMatrix();
  }
  /// A joint axis: not normalized; sometimes exactly along a signed coordinate axis.
  Eigen::Vector3d axis(double coordinate_axis_fraction) {
    const double scale = uniform(0.2, 3.0);
    if (chance(coordinate_axis_fraction)) {
      Eigen::Vector3d a = Eigen::Vector3d::Zero();
      a[integer(0, 2)] = chance(0.5) ? scale : -scale;
      return a;
    }
    return scale * direction();
  }
  /// A full physical inertia about the COM (kg m^2): principal moments from random second moments
  /// (Ixx = Syy + Szz, ...), which satisfy the triangle inequality, turned by a random rotation.
  Eigen::Matrix3d inertia(double mass) {
    const Eigen::Vector3d second(mass * uniform(1e-4, 2e-2), mass * uniform(1e-4, 2e-2), mass * uniform(1e-4, 2e-2));
    const Eigen::Vector3d principal(second.y() + second.z(), second.x() + second.z(), second.x() + second.y());
    const Eigen::Matrix3d r = rotation();
    const Eigen::Matrix3d i = r * principal.asDiagonal() * r.transpose();
    return 0.5 * (i + i.transpose());
  }
  /// Apparent gravity: a random direction, magnitude 5..15 m/s^2.
  Eigen::Vector3d gravity() { return uniform(5.0, 15.0) * direction(); }

  gravcomp::ChainSpec chain(int n, const RandomChainOptions& options = {}) {
    gravcomp::ChainSpec spec;
    spec.base_name = "random_base";
    for (int i = 0; i < n; ++i) {
      gravcomp::JointSpec joint;
      joint.name = "joint" + std::to_string(i);
      joint.link_name = "link" + std::to_string(i);
      joint.type = chance(options.prismatic_fraction) ? gravcomp::JointType::Prismatic : gravcomp::JointType::Revolute;
      joint.rotation = rotation();
      joint.position = vector(options.position_range);
      joint.axis = axis(options.coordinate_axis_fraction);
      if (chance(options.massless_fraction)) {
        joint.link.mass = 0.0;
        joint.link.inertia.setZero();
      } else {
        joint.link.mass = uniform(0.1, 5.0);
        joint.link.inertia = inertia(joint.link.mass);
      }
      joint.link.com = vector(options.com_range);
      if (chance(options.limited_fraction)) {
        const double half = joint.type == gravcomp::JointType::Revolute ? 3.0 : 0.5;
        joint.lower = uniform(-half, 0.0);
        joint.upper = uniform(0.0, half);
      }
      spec.joints.push_back(joint);
    }
    spec.tool_point = vector(options.tool_range);
    return spec;
  }

  /// Joint positions: revolute in [-pi, pi] rad, prismatic in [-0.5, 0.5] m (limits ignored).
  Eigen::VectorXd jointPositions(const gravcomp::ChainSpec& spec) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(spec.joints.size()));
    for (Eigen::Index i = 0; i < q.size(); ++i)
      q[i] = spec.joints[static_cast<std::size_t>(i)].type == gravcomp::JointType::Revolute
                 ? uniform(-3.14159265358979323846, 3.14159265358979323846)
                 : uniform(-0.5, 0.5);
    return q;
  }

  std::mt19937_64& engine() { return engine_; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace gravcomp_test
