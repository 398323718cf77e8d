// Closed forms derived by hand: a pendulum, the textbook two-link planar arm, vertical and tilted
// sliders and a revolute-prismatic (polar) arm. Signs: G is what the actuator applies to hold,
// G = +dV/dq with V the potential energy, i.e. the opposite of the gravity moment about the axis.

#include <cmath>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::ChainSpec;
using gravcomp::Dynamic;
using gravcomp::JointSpec;
using gravcomp::JointType;

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

Eigen::VectorXd compensate(const ChainSpec& spec, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  const Chain<double, Dynamic> chain(spec);
  gravcomp::Workspace<double, Dynamic> ws(chain);
  Eigen::VectorXd tau(chain.size());
  EXPECT_EQ(gravcomp::compensation(chain, ws, q, g, tau), gravcomp::Status::Ok);
  return tau;
}

JointSpec revolute(const Eigen::Vector3d& position, const Eigen::Vector3d& axis, double mass, const Eigen::Vector3d& com) {
  JointSpec j;
  j.type = JointType::Revolute;
  j.position = position;
  j.axis = axis;
  j.link.mass = mass;
  j.link.com = com;
  return j;
}

// A revolute joint about z with the COM at distance L along the link's x; gravity along -y.
// The COM sits at L (cos q, sin q, 0), so V = -m g_B . r = m g L sin q and G = dV/dq = m g L cos q.
// At q = 0 the arm is horizontal: gravity turns it clockwise (negative about z), so the actuator
// must push positive: G(0) = +m g L.
TEST(ClosedForm, PendulumAboutZUnderGravityAlongMinusY) {
  const double m = 1.7, length = 0.35;
  ChainSpec spec;
  spec.joints.push_back(revolute(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), m, Eigen::Vector3d(length, 0, 0)));
  for (double q = -kPi; q <= kPi; q += kPi / 12) {
    const Eigen::VectorXd tau = compensate(spec, Eigen::VectorXd::Constant(1, q), Eigen::Vector3d(0, -kG, 0));
    EXPECT_NEAR(tau[0], m * kG * length * std::cos(q), 1e-12) << "q = " << q;
  }
  EXPECT_GT(compensate(spec, Eigen::VectorXd::Zero(1), Eigen::Vector3d(0, -kG, 0))[0], 0.0);
}

// Same pendulum, axis given as -3 z (not normalized): the link turns the other way, the COM is at
// L (cos q, -sin q, 0), V = -m g L sin q and G = -m g L cos q.
TEST(ClosedForm, PendulumWithReversedUnnormalizedAxis) {
  const double m = 0.8, length = 0.5;
  ChainSpec spec;
  spec.joints.push_back(revolute(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -3), m, Eigen::Vector3d(length, 0, 0)));
  for (double q = -kPi; q <= kPi; q += kPi / 12) {
    const Eigen::VectorXd tau = compensate(spec, Eigen::VectorXd::Constant(1, q), Eigen::Vector3d(0, -kG, 0));
    EXPECT_NEAR(tau[0], -m * kG * length * std::cos(q), 1e-12) << "q = " << q;
  }
}

// A pendulum whose joint sits away from the base origin and whose COM has components along the
// axis: neither changes the torque (only the lever arm perpendicular to the axis counts).
TEST(ClosedForm, PendulumOffsetAndAxialComDoNotMatter) {
  const double m = 2.0, length = 0.25;
  ChainSpec spec;
  spec.joints.push_back(revolute(Eigen::Vector3d(0.3, -0.2, 0.7), Eigen::Vector3d::UnitZ(), m,
                                 Eigen::Vector3d(length, 0, 0.4)));
  for (double q = -kPi; q <= kPi; q += kPi / 7) {
    const Eigen::VectorXd tau = compensate(spec, Eigen::VectorXd::Constant(1, q), Eigen::Vector3d(0, -kG, 0));
    EXPECT_NEAR(tau[0], m * kG * length * std::cos(q), 1e-12) << "q = " << q;
  }
}

// Textbook planar two-link arm (e.g. Spong, Hutchinson & Vidyasagar), both joints about z,
// gravity -y, COMs at lc1, lc2 along the links, link 1 of length l1:
//   G1 = (m1 lc1 + m2 l1) g cos q1 + m2 lc2 g cos(q1 + q2),   G2 = m2 lc2 g cos(q1 + q2).
TEST(ClosedForm, TwoLinkPlanarArm) {
  const double m1 = 1.3, m2 = 0.9, l1 = 0.6, lc1 = 0.28, lc2 = 0.21;
  ChainSpec spec;
  spec.joints.push_back(revolute(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), m1, Eigen::Vector3d(lc1, 0, 0)));
  spec.joints.push_back(revolute(Eigen::Vector3d(l1, 0, 0), Eigen::Vector3d::UnitZ(), m2, Eigen::Vector3d(lc2, 0, 0)));
  for (double q1 = -kPi; q1 <= kPi; q1 += kPi / 6) {
    for (double q2 = -kPi; q2 <= kPi; q2 += kPi / 6) {
      const Eigen::VectorXd tau = compensate(spec, Eigen::Vector2d(q1, q2), Eigen::Vector3d(0, -kG, 0));
      const double g2 = m2 * lc2 * kG * std::cos(q1 + q2);
      const double g1 = (m1 * lc1 + m2 * l1) * kG * std::cos(q1) + g2;
      EXPECT_NEAR(tau[0], g1, 1e-12) << "q = " << q1 << ", " << q2;
      EXPECT_NEAR(tau[1], g2, 1e-12) << "q = " << q1 << ", " << q2;
    }
  }
}

// A vertical slider, axis +z, level gravity (0, 0, -g): moving up raises the mass, V = m g (z0 + q),
// so G = dV/dq = +m g (the actuator pushes up), whatever q is. Axis -z: G = -m g.
TEST(ClosedForm, VerticalSlider) {
  const double m = 3.2;
  for (double sign : {1.0, -1.0}) {
    ChainSpec spec;
    JointSpec j;
    j.type = JointType::Prismatic;
    j.position = Eigen::Vector3d(0.1, 0.2, 0.3);
    j.axis = Eigen::Vector3d(0, 0, 2.5 * sign);
    j.link.mass = m;
    j.link.com = Eigen::Vector3d(0.05, -0.02, 0.1);
    spec.joints.push_back(j);
    for (double q : {-0.4, 0.0, 0.25, 1.0}) {
      const Eigen::VectorXd tau = compensate(spec, Eigen::VectorXd::Constant(1, q), Eigen::Vector3d(0, 0, -kG));
      EXPECT_NEAR(tau[0], sign * m * kG, 1e-12) << "axis sign " << sign << ", q = " << q;
    }
  }
}

// A slider tilted by beta from the vertical (axis in the x-z plane): G = m g cos(beta).
TEST(ClosedForm, TiltedSlider) {
  const double m = 1.1;
  for (double beta = 0.0; beta <= kPi; beta += kPi / 8) {
    ChainSpec spec;
    JointSpec j;
    j.type = JointType::Prismatic;
    j.axis = Eigen::Vector3d(std::sin(beta), 0, std::cos(beta));
    j.link.mass = m;
    spec.joints.push_back(j);
    const Eigen::VectorXd tau = compensate(spec, Eigen::VectorXd::Constant(1, 0.3), Eigen::Vector3d(0, 0, -kG));
    EXPECT_NEAR(tau[0], m * kG * std::cos(beta), 1e-12) << "beta = " << beta;
  }
}

// A polar arm: a revolute joint about z (gravity -y) carrying a slider along the arm's x.
// Link 1 has its COM at lc1 along x; link 2 (mass m2) sits at q2 (cos q1, sin q1, 0).
// V = (m1 lc1 + m2 q2) g sin q1:  G1 = (m1 lc1 + m2 q2) g cos q1,  G2 = m2 g sin q1.
TEST(ClosedForm, RevolutePrismaticPolarArm) {
  const double m1 = 0.7, m2 = 1.9, lc1 = 0.15;
  ChainSpec spec;
  spec.joints.push_back(revolute(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), m1, Eigen::Vector3d(lc1, 0, 0)));
  JointSpec slider;
  slider.type = JointType::Prismatic;
  slider.axis = Eigen::Vector3d::UnitX();
  slider.link.mass = m2;
  spec.joints.push_back(slider);
  for (double q1 = -kPi; q1 <= kPi; q1 += kPi / 6) {
    for (double q2 : {-0.2, 0.0, 0.35, 0.8}) {
      const Eigen::VectorXd tau = compensate(spec, Eigen::Vector2d(q1, q2), Eigen::Vector3d(0, -kG, 0));
      EXPECT_NEAR(tau[0], (m1 * lc1 + m2 * q2) * kG * std::cos(q1), 1e-12) << "q = " << q1 << ", " << q2;
      EXPECT_NEAR(tau[1], m2 * kG * std::sin(q1), 1e-12) << "q = " << q1 << ", " << q2;
    }
  }
}

// Zero gravity (free fall): nothing to compensate.
TEST(ClosedForm, FreeFallNeedsNoCompensation) {
  ChainSpec spec;
  spec.joints.push_back(revolute(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY(), 2.0, Eigen::Vector3d(0.3, 0, 0)));
  spec.joints.push_back(revolute(Eigen::Vector3d(0.4, 0, 0), Eigen::Vector3d::UnitY(), 1.0, Eigen::Vector3d(0.2, 0, 0)));
  const Eigen::VectorXd tau = compensate(spec, Eigen::Vector2d(0.3, -0.7), Eigen::Vector3d::Zero());
  EXPECT_EQ(tau, Eigen::Vector2d::Zero());
}

}  // namespace
