// Closed forms for what scripts/mutants.sh found no core test looking at: each test here kills a
// mutant of scripts/mutants.txt that survived the rest of the suite (named in the comment).

#include <cmath>

#include <gtest/gtest.h>

#include "gravcomp/envelope.hpp"
#include "gravcomp/gravcomp.hpp"

namespace {
using gravcomp::Status;
using DynChain = gravcomp::Chain<double, gravcomp::Dynamic>;

// One revolute joint about z at the base origin, its link's centre of mass on the joint's origin
// (so that no force of any kind has a lever about the axis), with rotational inertia `inertia`
// (kg m^2, link frame = joint frame).
DynChain spinningBody(const Eigen::Matrix3d& inertia) {
  gravcomp::ChainSpec spec;
  gravcomp::JointSpec joint;
  joint.name = "j";
  joint.link_name = "body";
  joint.link.mass = 2.0;
  joint.link.inertia = inertia;
  spec.joints.push_back(joint);
  return DynChain(spec);
}

double holdTorque(const DynChain& chain, double q, const Eigen::Vector3d& w_B) {
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
  gravcomp::BaseSensorReadings<double> base;
  base.specific_force.setZero();  // free fall: nothing but the rotation
  base.angular_velocity = w_B;
  Eigen::VectorXd tau(1);
  EXPECT_EQ(gravcomp::exactCompensation(chain, ws, Eigen::VectorXd::Constant(1, q), base, tau), Status::Ok);
  return tau[0];
}

// Unequal principal moments, with a product of inertia that couples x and y (physical: the
// principal moments 0.179, 0.321, 0.4 kg m^2 meet the triangle inequality).
Eigen::Matrix3d unbalancedInertia() {
  Eigen::Matrix3d inertia;
  inertia << 0.2, 0.05, 0.0, 0.05, 0.3, 0.0, 0.0, 0.0, 0.4;
  return inertia;
}

// Mutant exact-gyroscopic-dropped. A body turning steadily with its base about an axis that is
// not one of its principal axes needs a moment w x (I w): in J, w_J = w (cos q, -sin q, 0), and
// its z component Ixy (wx^2 - wy^2) + (Iyy - Ixx) wx wy = w^2 (Ixy cos 2q - (Iyy - Ixx)/2 sin 2q).
TEST(MutantGuard, ABodySpinningAboutANonPrincipalAxisNeedsTheGyroscopicMoment) {
  const Eigen::Matrix3d inertia = unbalancedInertia();
  const DynChain chain = spinningBody(inertia);
  const double w = 2.5, ixx = inertia(0, 0), iyy = inertia(1, 1), ixy = inertia(0, 1);
  for (double q : {0.0, 0.4, 1.1, -2.3}) {
    const double expected = w * w * (ixy * std::cos(2 * q) - 0.5 * (iyy - ixx) * std::sin(2 * q));
    EXPECT_NEAR(holdTorque(chain, q, Eigen::Vector3d(w, 0, 0)), expected, 1e-13) << "q = " << q;
  }
  EXPECT_NEAR(holdTorque(chain, 0.0, Eigen::Vector3d(w, 0, 0)), 0.05 * w * w, 1e-13);  // Ixy w^2, by hand
}

// The same for any rate, worked in the base frame instead: the body's inertia there is
// R I R^T with R = Rz(q), and the joint holds z . (w x (R I R^T) w).
TEST(MutantGuard, TheGyroscopicMomentInTheBaseFrameForAnyRate) {
  const Eigen::Matrix3d inertia = unbalancedInertia();
  const DynChain chain = spinningBody(inertia);
  for (const Eigen::Vector3d& w : {Eigen::Vector3d(1.0, -2.0, 0.5), Eigen::Vector3d(-0.3, 0.7, 3.0)}) {
    for (double q : {0.3, -1.2}) {
      const double c = std::cos(q), s = std::sin(q);
      Eigen::Matrix3d r;
      r << c, -s, 0, s, c, 0, 0, 0, 1;
      const Eigen::Matrix3d inertia_B = r * inertia * r.transpose();
      const Eigen::Vector3d momentum = inertia_B * w;
      const double expected = w.x() * momentum.y() - w.y() * momentum.x();
      EXPECT_NEAR(holdTorque(chain, q, w), expected, 1e-13) << "q = " << q << ", w = " << w.transpose();
    }
  }
}

// The envelope's closed form, worked by hand. With no horizontal acceleration and the vertical
// one from -2 g to 0, the apparent gravity is w u with w anywhere in [-g, g] and u within the
// tilt limit t of B's z: the largest a . g_B is g |a| max_u |a^ . u|, that is g |a| cos(alpha - t)
// for a at alpha > t from z (and below 90 degrees), with u in the plane of a and z.
// Mutants envelope-cone-edge-sign and envelope-cone-clamp-dropped.
TEST(MutantGuard, TheWorstBaseStateOfATiltConeIsAtItsEdge) {
  gravcomp::BaseMotionLimits bounds;
  bounds.tilt_max = 0.35;
  bounds.vertical_min = -2.0 * gravcomp::kStandardGravity;
  bounds.vertical_max = 0.0;
  const double g = bounds.gravity_magnitude;
  for (double alpha : {0.6, 1.0, 1.4}) {
    for (double azimuth : {0.0, 2.0}) {
      const Eigen::Vector3d a =
          1.7 * Eigen::Vector3d(std::sin(alpha) * std::cos(azimuth), std::sin(alpha) * std::sin(azimuth), std::cos(alpha));
      const double expected = g * 1.7 * std::cos(alpha - bounds.tilt_max);
      const gravcomp::WorstBaseState worst = gravcomp::maximizeOverBaseMotion(a, bounds);
      EXPECT_NEAR(worst.value, expected, 1e-12) << "alpha = " << alpha;
      EXPECT_NEAR(gravcomp::worstMagnitude(a, bounds), expected, 1e-12) << "alpha = " << alpha;
      // The state is one the bounds allow and gives that value.
      EXPECT_NEAR(a.dot(worst.g_B), expected, 1e-12);
      EXPECT_LE(std::acos(std::abs(worst.g_B.normalized().z())), bounds.tilt_max + 1e-12);
      EXPECT_LE(worst.g_B.norm(), g * (1 + 1e-12));
    }
  }
}

// A pendulum on a horizontal axis (x) with its centre of mass r along y: the hold torque is
// m r g (n . u) for apparent gravity -g u, n = (0, -sin q, cos q). Within the joint range
// [0.5, 1.2] rad and tilts up to t = 0.3 rad, the worst case is m r g cos(0.5 - t) at the lower
// limit, and m r g cos(0.5) on a level base. Mutant envelope-refine-leaves-range.
TEST(MutantGuard, ThePendulumsEnvelopeStaysWithinItsJointRange) {
  const double m = 1.2, r = 0.4;
  gravcomp::ChainSpec spec;
  gravcomp::JointSpec joint;
  joint.name = "pivot";
  joint.link_name = "bob";
  joint.axis = Eigen::Vector3d::UnitX();
  joint.link.mass = m;
  joint.link.com = Eigen::Vector3d(0, r, 0);
  joint.lower = 0.5;
  joint.upper = 1.2;
  spec.joints.push_back(joint);
  const DynChain chain(spec);
  gravcomp::BaseMotionLimits bounds;
  bounds.tilt_max = 0.3;
  const double g = bounds.gravity_magnitude;
  const gravcomp::Envelope envelope = gravcomp::actuatorEnvelope(chain, bounds);
  ASSERT_EQ(envelope.joints.size(), 1u);
  const gravcomp::OutputWorstCase& pivot = envelope.joints[0];
  EXPECT_NEAR(pivot.worst, m * r * g * std::cos(0.5 - 0.3), 1e-9);
  EXPECT_NEAR(pivot.level, m * r * g * std::cos(0.5), 1e-9);
  EXPECT_NEAR(pivot.q[0], 0.5, 1e-9);
  EXPECT_NEAR(pivot.level_q[0], 0.5, 1e-9);
}

}  // namespace
