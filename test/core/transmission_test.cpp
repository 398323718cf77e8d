// LinearTransmission: virtual work (tau_m . dm = tau_j . dq for m = T q), round trips, and the
// model errors for a T that is not a usable transmission.

#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::Dynamic;
using gravcomp::LinearTransmission;
using gravcomp::ModelError;
using gravcomp::Status;
using gravcomp_test::RandomChainGenerator;

/// A well-conditioned T: gear ratios 5..150 on the diagonal, coupling below it (like cables).
Eigen::MatrixXd randomTransmission(RandomChainGenerator& random, int n) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(n, n);
  for (int r = 0; r < n; ++r) {
    t(r, r) = random.uniform(5.0, 150.0) * (random.chance(0.2) ? -1.0 : 1.0);
    for (int c = 0; c < r; ++c) t(r, c) = random.uniform(-0.3, 0.3) * std::abs(t(r, r));
  }
  return t;
}

Eigen::VectorXd randomVector(RandomChainGenerator& random, int n, double range) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = random.uniform(-range, range);
  return v;
}

TEST(Transmission, VirtualWork) {
  for (std::uint64_t seed = 4000; seed < 4020; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const int n = random.integer(1, 7);
    const Eigen::MatrixXd t = randomTransmission(random, n);
    const LinearTransmission<double, Dynamic> transmission(t);
    EXPECT_EQ(transmission.size(), n);
    EXPECT_EQ(transmission.jointToMotor(), t);
    const Eigen::VectorXd tau_joint = randomVector(random, n, 10.0);
    Eigen::VectorXd tau_motor(n), dm(n);
    ASSERT_EQ(transmission.motorTorques(tau_joint, tau_motor), Status::Ok);
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd dq = randomVector(random, n, 1.0);
      ASSERT_EQ(transmission.motorPositions(dq, dm), Status::Ok);
      EXPECT_TRUE(gravcomp_test::matricesAgree(dm, t * dq, 1e-14));  // m = T q
      const double joint_work = tau_joint.dot(dq);
      EXPECT_NEAR(tau_motor.dot(dm), joint_work, 1e-11 * std::max(1.0, tau_joint.norm() * dq.norm()));
    }
  }
}

TEST(Transmission, RoundTrips) {
  for (std::uint64_t seed = 4100; seed < 4120; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const int n = random.integer(1, 7);
    const LinearTransmission<double, Dynamic> transmission(randomTransmission(random, n));
    const Eigen::VectorXd q = randomVector(random, n, 2.0), tau = randomVector(random, n, 10.0);
    Eigen::VectorXd m(n), q_back(n), tau_m(n), tau_back(n);
    ASSERT_EQ(transmission.motorPositions(q, m), Status::Ok);
    ASSERT_EQ(transmission.jointPositions(m, q_back), Status::Ok);
    EXPECT_TRUE(gravcomp_test::matricesAgree(q_back, q, 1e-12));
    ASSERT_EQ(transmission.motorTorques(tau, tau_m), Status::Ok);
    ASSERT_EQ(transmission.jointTorques(tau_m, tau_back), Status::Ok);
    EXPECT_TRUE(gravcomp_test::matricesAgree(tau_back, tau, 1e-12));
    // tau_joint = T^T tau_motor directly.
    EXPECT_TRUE(gravcomp_test::matricesAgree(tau_back, transmission.jointToMotor().transpose() * tau_m, 1e-12));
  }
}

TEST(Transmission, FixedSizeMatchesDynamic) {
  RandomChainGenerator random(4200);
  const Eigen::MatrixXd t = randomTransmission(random, 3);
  const LinearTransmission<double, 3> fixed{Eigen::Matrix3d(t)};
  const LinearTransmission<double, Dynamic> dynamic(t);
  const Eigen::Vector3d tau(1.5, -2.0, 30.0);
  Eigen::Vector3d out_fixed;
  Eigen::VectorXd out_dynamic(3);
  ASSERT_EQ(fixed.motorTorques(tau, out_fixed), Status::Ok);
  ASSERT_EQ(dynamic.motorTorques(Eigen::VectorXd(tau), out_dynamic), Status::Ok);
  EXPECT_TRUE(gravcomp_test::matricesAgree(out_fixed, out_dynamic, 1e-14));
}

TEST(Transmission, BadMatricesThrowModelError) {
  Eigen::Matrix3d singular;
  singular << 1, 2, 3, 2, 4, 6, 0, 0, 1;  // rows 0 and 1 dependent
  EXPECT_THROW((LinearTransmission<double, 3>{singular}), ModelError);
  EXPECT_THROW((LinearTransmission<double, Dynamic>{Eigen::MatrixXd(singular)}), ModelError);
  EXPECT_THROW((LinearTransmission<double, 3>{Eigen::Matrix3d::Zero()}), ModelError);
  EXPECT_THROW((LinearTransmission<double, Dynamic>{Eigen::MatrixXd::Ones(2, 3)}), ModelError);
  EXPECT_THROW((LinearTransmission<double, Dynamic>{Eigen::MatrixXd(0, 0)}), ModelError);
  Eigen::Matrix3d with_nan = Eigen::Matrix3d::Identity();
  with_nan(1, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((LinearTransmission<double, 3>{with_nan}), ModelError);
  Eigen::Matrix3d with_inf = Eigen::Matrix3d::Identity();
  with_inf(0, 0) = std::numeric_limits<double>::infinity();
  EXPECT_THROW((LinearTransmission<double, 3>{with_inf}), ModelError);
  try {
    LinearTransmission<double, Dynamic> t{Eigen::MatrixXd::Ones(2, 3)};
    FAIL() << "no exception";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("2 x 3"), std::string::npos) << e.what();
  }
}

TEST(Transmission, BadVectorsAreReported) {
  const LinearTransmission<double, Dynamic> transmission(Eigen::MatrixXd::Identity(3, 3) * 10.0);
  Eigen::VectorXd out = Eigen::VectorXd::Constant(3, 7.0);
  EXPECT_EQ(transmission.motorTorques(Eigen::VectorXd::Ones(2), out), Status::SizeMismatch);
  Eigen::VectorXd short_out(2);
  EXPECT_EQ(transmission.motorTorques(Eigen::VectorXd::Ones(3), short_out), Status::SizeMismatch);
  Eigen::VectorXd bad = Eigen::VectorXd::Ones(3);
  bad[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(transmission.motorTorques(bad, out), Status::NonFiniteInput);
  EXPECT_EQ(out, Eigen::VectorXd::Zero(3));
}

}  // namespace
