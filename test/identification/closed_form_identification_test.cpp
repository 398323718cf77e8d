// MassIdentifier against a closed form it shares no code with: a two-link planar arm (both axes
// along y) whose hold torques are written out by hand, tau = sum m (p_x g_z - p_z g_x) over the
// links beyond each joint (the torque that holds the pose, the compensation's sign).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"

namespace {

using gravcomp::identification::MassIdentifier;
using gravcomp::identification::Result;

constexpr double kUpperLength = 0.45;  // m, joint 1 to joint 2 along link 1's x

struct PlanarTruth {
  double m1 = 2.3, m2 = 1.1;                                   // kg
  Eigen::Vector3d c1{0.21, 0.0, 0.015}, c2{0.17, 0.0, -0.02};  // m, each link's own frame
};

// A point (x, 0, z) of a frame turned by q about y, in the frame it turns in.
Eigen::Vector3d turnedAboutY(double q, const Eigen::Vector3d& p) {
  return {p.x() * std::cos(q) + p.z() * std::sin(q), 0.0, -p.x() * std::sin(q) + p.z() * std::cos(q)};
}

Eigen::Vector2d handTorques(const PlanarTruth& t, const Eigen::Vector2d& q, const Eigen::Vector3d& g) {
  const Eigen::Vector3d elbow = turnedAboutY(q[0], Eigen::Vector3d(kUpperLength, 0, 0));
  const Eigen::Vector3d com1 = turnedAboutY(q[0], t.c1);
  const Eigen::Vector3d com2_from_elbow = turnedAboutY(q[0] + q[1], t.c2);
  const Eigen::Vector3d com2 = elbow + com2_from_elbow;
  const auto moment = [&](double m, const Eigen::Vector3d& p) { return m * (p.x() * g.z() - p.z() * g.x()); };
  return {moment(t.m1, com1) + moment(t.m2, com2), moment(t.m2, com2_from_elbow)};
}

// The same arm with other masses and centres of mass: the nominal model the holds correct.
gravcomp::ChainSpec planarArm() {
  gravcomp::ChainSpec spec;
  for (int j = 0; j < 2; ++j) {
    gravcomp::JointSpec joint;
    joint.name = j == 0 ? "shoulder" : "elbow";
    joint.link_name = j == 0 ? "upper" : "fore";
    joint.position = j == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(kUpperLength, 0, 0);
    joint.axis = Eigen::Vector3d::UnitY();
    joint.link.mass = j == 0 ? 2.0 : 1.4;
    joint.link.com = j == 0 ? Eigen::Vector3d(0.2, 0.01, 0.0) : Eigen::Vector3d(0.15, 0.0, 0.0);
    joint.link.inertia = 0.01 * Eigen::Matrix3d::Identity();
    spec.joints.push_back(joint);
  }
  return spec;
}

TEST(ClosedFormIdentification, TwoLinkPlanarArmRecoversItsFourCombinations) {
  const gravcomp::Chain<double, gravcomp::Dynamic> nominal(planarArm());
  const PlanarTruth truth;
  MassIdentifier<gravcomp::Dynamic> identifier(nominal);
  double largest = 0.0;
  for (int k = 0; k < 24; ++k) {
    const Eigen::Vector2d q(-1.2 + 0.11 * k, 1.5 - 0.13 * k);
    const double tilt = 0.3 * std::sin(0.7 * k);  // rad about y, and a little about x
    const Eigen::Vector3d g = 9.81 * Eigen::Vector3d(std::sin(tilt), 0.05 * std::cos(k), -std::cos(tilt));
    const Eigen::Vector2d tau = handTorques(truth, q, g);
    largest = std::max(largest, tau.cwiseAbs().maxCoeff());
    ASSERT_EQ(identifier.addHold(q, g, tau), gravcomp::Status::Ok);
  }
  const Result r = identifier.solve();
  // Joint 2 sees link 2's first moment in the plane (x, z); joint 1 adds link 1's, with link 2's
  // mass at the elbow folded into link 1's x moment. The y moments and link 1's mass load nothing.
  EXPECT_EQ(r.rank, 4);
  EXPECT_EQ(r.parameter_count, 8);
  EXPECT_EQ(static_cast<int>(r.kept_nominal.size()), 4);
  EXPECT_TRUE(r.fixes.empty());
  const double tolerance = 1e-12 * truth.m1;
  EXPECT_NEAR(r.theta[1] + kUpperLength * r.theta[4], truth.m1 * truth.c1.x() + kUpperLength * truth.m2, tolerance);
  EXPECT_NEAR(r.theta[3], truth.m1 * truth.c1.z(), tolerance);
  EXPECT_NEAR(r.theta[5], truth.m2 * truth.c2.x(), tolerance);
  EXPECT_NEAR(r.theta[7], truth.m2 * truth.c2.z(), tolerance);
  // What the holds cannot see stays nominal: link 1's mass, and both y moments.
  EXPECT_DOUBLE_EQ(r.theta[0], 2.0);
  EXPECT_NEAR(r.theta[2], 2.0 * 0.01, 1e-15);
  EXPECT_NEAR(r.theta[6], 0.0, 1e-15);
  // Noise-free: the residual is rounding.
  ASSERT_TRUE(std::isfinite(r.sigma_residual));
  EXPECT_LT(r.sigma_residual, 1e-12 * largest);
  for (const auto& c : r.identified) {
    ASSERT_TRUE(std::isfinite(c.sigma));
    EXPECT_LT(c.sigma, 1e-10);
  }
}

}  // namespace
