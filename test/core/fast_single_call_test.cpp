// The single calls take their sines from fastSinCos: compensation(), forwardKinematics() and
// exactCompensation() against the same quantities built with libm's sin and cos (the reference
// model's transforms), within 1e-12 relative, over the polynomial's range and beyond it.
#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "reference_model.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::Status;
using gravcomp::Workspace;
using Isometry = Chain<double, Dynamic>::Isometry;

// G(q, g) from link poses composed with libm (compensationFromPoses takes no sines of its own).
Eigen::VectorXd libmCompensation(const gravcomp::ChainSpec& spec, const Chain<double, Dynamic>& chain,
                                 const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  const auto transforms = gravcomp_test::linkTransforms<double>(spec, q);
  std::vector<Isometry> poses;
  for (const auto& x : transforms) poses.emplace_back(x);
  Eigen::VectorXd tau(chain.size());
  EXPECT_EQ(gravcomp::compensationFromPoses(chain, poses, g, tau), Status::Ok);
  return tau;
}

// Revolute angles within +-range (prismatic joints keep their usual travel).
Eigen::VectorXd anglesWithin(gravcomp_test::RandomChainGenerator& random, const gravcomp::ChainSpec& spec, double range) {
  Eigen::VectorXd q = random.jointPositions(spec);
  for (Eigen::Index i = 0; i < q.size(); ++i)
    if (spec.joints[static_cast<std::size_t>(i)].type == gravcomp::JointType::Revolute) q[i] = random.uniform(-range, range);
  return q;
}

TEST(FastSingleCall, CompensationMatchesLibmWithinOneInTenToTheTwelve) {
  double worst = 0;
  for (std::uint64_t seed = 4100; seed < 4160; ++seed) {
    gravcomp_test::RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(random.integer(1, 50));
    const Chain<double, Dynamic> chain(spec);
    Workspace<double, Dynamic> ws(chain);
    for (double range : {3.2, 100.0, 1e4, gravcomp::kFastTrigRange, 1e7}) {  // the last is libm's
      SCOPED_TRACE(::testing::Message() << "seed " << seed << ", n " << chain.size() << ", |q| <= " << range);
      const Eigen::VectorXd q = anglesWithin(random, spec, range);
      const Eigen::Vector3d g = random.gravity();
      Eigen::VectorXd tau(chain.size());
      ASSERT_EQ(gravcomp::compensation(chain, ws, q, g, tau), Status::Ok);
      const Eigen::VectorXd reference = libmCompensation(spec, chain, q, g);
      EXPECT_TRUE(gravcomp_test::torquesAgree(tau, reference, 1e-12));
      worst = std::max(worst, (tau - reference).cwiseAbs().maxCoeff() / gravcomp_test::torqueScale(reference));
    }
  }
  RecordProperty("worst_relative_difference", std::to_string(worst));
}

TEST(FastSingleCall, FixedSizesTakeTheSamePath) {
  gravcomp_test::RandomChainGenerator random(4200);
  const gravcomp::ChainSpec spec = random.chain(7);
  const Chain<double, 7> chain(spec);
  const Chain<double, Dynamic> dynamic(spec);
  Workspace<double, 7> ws(chain);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = anglesWithin(random, spec, 50.0);
    const Eigen::Vector3d g = random.gravity();
    gravcomp::JointVector<double, 7> tau;
    ASSERT_EQ(gravcomp::compensation(chain, ws, gravcomp::JointVector<double, 7>(q), g, tau), Status::Ok);
    EXPECT_TRUE(gravcomp_test::torquesAgree(tau, libmCompensation(spec, dynamic, q, g), 1e-12));
  }
}

TEST(FastSingleCall, ForwardKinematicsMatchesLibmPoses) {
  for (std::uint64_t seed = 4300; seed < 4320; ++seed) {
    gravcomp_test::RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(random.integer(1, 20));
    const Chain<double, Dynamic> chain(spec);
    Workspace<double, Dynamic> ws(chain);
    const Eigen::VectorXd q = anglesWithin(random, spec, 1e3);
    ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, q), Status::Ok);
    const auto reference = gravcomp_test::linkTransforms<double>(spec, q);
    for (int i = 0; i < chain.size(); ++i) {
      const Isometry pose = gravcomp::linkPose(chain, ws, i);
      const Eigen::Matrix4d expected = reference[static_cast<std::size_t>(i)];
      EXPECT_LE((pose.matrix() - expected).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, expected.cwiseAbs().maxCoeff()))
          << "seed " << seed << ", link " << i;
    }
  }
}

TEST(FastSingleCall, NonFiniteAnglesAreStillRefused) {
  gravcomp_test::RandomChainGenerator random(4400);
  const gravcomp::ChainSpec spec = random.chain(5);
  const Chain<double, Dynamic> chain(spec);
  Workspace<double, Dynamic> ws(chain);
  Eigen::VectorXd q = random.jointPositions(spec), tau = Eigen::VectorXd::Constant(5, 7.0);
  q[3] = NAN;
  EXPECT_EQ(gravcomp::compensation(chain, ws, q, Eigen::Vector3d(0, 0, -9.81), tau), Status::NonFiniteInput);
  EXPECT_TRUE(tau.isZero(0));
}

}  // namespace
