// RAVEN II transmissions (docs/design.md §3): the rotor ratios are the 12.25 gearbox times the capstan
// ratios, the cable coupling is the software's, and the software's diagonal gravity mapping divides
// the joint torque by the capstan ratio.

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::LinearTransmission;
using gravcomp::Status;
namespace raven = gravcomp::raven;

TEST(RavenTransmission, DiagonalIsGearboxTimesCapstan) {
  const Eigen::Matrix3d t = raven::motorTransmission();
  const Eigen::Matrix3d capstan = raven::softwareDiagonalTransmission();
  EXPECT_EQ(raven::kGearboxRatio, 12.25);
  const double published[3] = {136.2, 121.5, 2158.6};  // rad/rad, rad/rad, rad/m
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(t(i, i), published[i], 1e-9 * published[i]) << i;
    EXPECT_NEAR(12.25 * capstan(i, i), published[i], 1e-3 * published[i]) << i;
  }
  // Capstans from the pulley radii (docs/design.md §3).
  EXPECT_NEAR(capstan(0, 0), 63.095 / 5.675, 1e-12);
  EXPECT_NEAR(capstan(1, 1), (41.445 / 6.195) * (8.415 / 5.675), 1e-12);
  EXPECT_NEAR(capstan(2, 2), 1.0 / 5.675e-3, 1e-9);
  EXPECT_TRUE(capstan.isDiagonal(0.0));
}

// The software's coupling: m1 = TR1 th1, m2 = TR2 (th2 + 0.14545 th1),
// m3 = TR3 (d3 + 0.0077973826 th1 + 0.008077387 th2).
TEST(RavenTransmission, CableCouplingMatchesTheSoftware) {
  const LinearTransmission<double, 3> transmission(raven::motorTransmission());
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.5, 1.5, 0.4), Eigen::Vector3d(-0.2, 0.8, 0.3),
                                  Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.0, 1.0, 0.0)}) {
    Eigen::Vector3d m;
    ASSERT_EQ(transmission.motorPositions(q, m), Status::Ok);
    EXPECT_NEAR(m[0], 136.2 * q[0], 1e-9);
    EXPECT_NEAR(m[1], 121.5 * (q[1] + 0.14545 * q[0]), 1e-9);
    EXPECT_NEAR(m[2], 2158.6 * (q[2] + 0.0077973826 * q[0] + 0.008077387 * q[1]), 1e-9);
  }
}

TEST(RavenTransmission, SoftwareGravityMappingDividesByCapstan) {
  const LinearTransmission<double, 3> software(raven::softwareDiagonalTransmission());
  const Eigen::Vector3d tau_joint(0.42, -0.17, 2.3);  // N m, N m, N
  Eigen::Vector3d tau_gearbox;
  ASSERT_EQ(software.motorTorques(tau_joint, tau_gearbox), Status::Ok);
  EXPECT_NEAR(tau_gearbox[0], tau_joint[0] / (63.095 / 5.675), 1e-15);
  EXPECT_NEAR(tau_gearbox[1], tau_joint[1] / ((41.445 / 6.195) * (8.415 / 5.675)), 1e-15);
  EXPECT_NEAR(tau_gearbox[2], tau_joint[2] * 5.675e-3, 1e-15);  // capstan torque = force * radius
}

// Through the full T the rotor torques do the same virtual work as the joint torques.
TEST(RavenTransmission, RotorTorquesByVirtualWork) {
  const Eigen::Matrix3d t = raven::motorTransmission();
  const LinearTransmission<double, 3> transmission(t);
  const Eigen::Vector3d tau_joint(0.3, 0.2, -1.5);
  Eigen::Vector3d tau_motor;
  ASSERT_EQ(transmission.motorTorques(tau_joint, tau_motor), Status::Ok);
  EXPECT_TRUE(gravcomp_test::matricesAgree(t.transpose() * tau_motor, tau_joint, 1e-14));
}

}  // namespace
