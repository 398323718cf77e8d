// forwardKinematics(), linkPose(), toolPosition() against the test's own 4x4 forward kinematics;
// toolJacobian() against central differences of the tool position (linear rows) and of the last
// link's rotation (angular rows: dR/dq_i R^T = [w_i]x).

#include <cstdint>
#include <limits>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "reference_model.hpp"
#include "chain_sizes.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::Status;
using gravcomp::Workspace;
using gravcomp_test::RandomChainGenerator;

template <int N>
void posesMatch(std::uint64_t first_seed, int n) {
  for (std::uint64_t seed = first_seed; seed < first_seed + 10; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ", N = " << n);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(n);
    const Chain<double, N> chain(spec);
    Workspace<double, N> ws(chain);
    for (int pose = 0; pose < 3; ++pose) {
      const Eigen::VectorXd q = random.jointPositions(spec);
      const gravcomp::JointVector<double, N> q_n = q;
      ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, q_n), Status::Ok);
      const auto reference = gravcomp_test::linkTransforms<double>(spec, q);
      for (int i = 0; i < n; ++i)
        EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::linkPose(chain, ws, i).matrix(),
                                                 reference[static_cast<std::size_t>(i)], 1e-12))
            << "link " << i << ", pose " << pose;
      EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::toolPosition(chain, ws),
                                               gravcomp_test::toolPoint<double>(spec, q), 1e-12))
          << "pose " << pose;
    }
  }
}

template <typename Size>
class KinematicsBySize : public ::testing::Test {};
TYPED_TEST_SUITE(KinematicsBySize, gravcomp_test::CompiledSizes, gravcomp_test::ChainSizeName);

TYPED_TEST(KinematicsBySize, LinkPosesAndToolMatchIndependentFk) { posesMatch<TypeParam::kN>(TypeParam::kSeed, TypeParam::kLinks); }

// Joint frames in the workspace: their z is the joint axis in B and their origin is the link origin.
TEST(Kinematics, WorkspaceJointFramesCarryTheAxes) {
  for (std::uint64_t seed = 2400; seed < 2410; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(8);
    const Chain<double, Dynamic> chain(spec);
    Workspace<double, Dynamic> ws(chain);
    const Eigen::VectorXd q = random.jointPositions(spec);
    ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, q), Status::Ok);
    const auto reference = gravcomp_test::linkTransforms<double>(spec, q);
    for (int i = 0; i < 8; ++i) {
      const Eigen::Matrix4d& x = reference[static_cast<std::size_t>(i)];
      const Eigen::Vector3d axis = x.topLeftCorner<3, 3>() * spec.joints[static_cast<std::size_t>(i)].axis.normalized();
      EXPECT_TRUE(gravcomp_test::matricesAgree(ws.rotation[static_cast<std::size_t>(i)].col(2), axis, 1e-12)) << i;
      EXPECT_TRUE(gravcomp_test::matricesAgree(ws.position[static_cast<std::size_t>(i)], x.topRightCorner<3, 1>(), 1e-12)) << i;
      EXPECT_NEAR(ws.rotation[static_cast<std::size_t>(i)].determinant(), 1.0, 1e-12) << i;
    }
  }
}

Eigen::Matrix3d lastLinkRotation(const gravcomp::ChainSpec& spec, const Eigen::VectorXd& q) {
  return gravcomp_test::linkTransforms<double>(spec, q).back().topLeftCorner<3, 3>();
}

Eigen::Vector3d vee(const Eigen::Matrix3d& skew) {
  return 0.5 * Eigen::Vector3d(skew(2, 1) - skew(1, 2), skew(0, 2) - skew(2, 0), skew(1, 0) - skew(0, 1));
}

template <int N>
void jacobianMatchesFiniteDifferences(std::uint64_t first_seed, int n) {
  const double h = 1e-6;
  for (std::uint64_t seed = first_seed; seed < first_seed + 10; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ", N = " << n);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(n);
    const Chain<double, N> chain(spec);
    Workspace<double, N> ws(chain);
    const Eigen::VectorXd q = random.jointPositions(spec);
    const gravcomp::JointVector<double, N> q_n = q;
    typename Chain<double, N>::Jacobian jacobian(6, n);
    ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, q_n), Status::Ok);
    ASSERT_EQ(gravcomp::toolJacobian(chain, ws, jacobian), Status::Ok);

    // Linear rows from the library's own toolPosition(); angular rows from the independent FK.
    Eigen::MatrixXd numeric(6, n);
    const Eigen::Matrix3d rotation = lastLinkRotation(spec, q);
    for (int i = 0; i < n; ++i) {
      gravcomp::JointVector<double, N> plus = q_n, minus = q_n;
      plus[i] += h;
      minus[i] -= h;
      ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, plus), Status::Ok);
      const Eigen::Vector3d tool_plus = gravcomp::toolPosition(chain, ws);
      ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, minus), Status::Ok);
      const Eigen::Vector3d tool_minus = gravcomp::toolPosition(chain, ws);
      numeric.block<3, 1>(0, i) = (tool_plus - tool_minus) / (2 * h);
      const Eigen::Matrix3d r_plus = lastLinkRotation(spec, plus), r_minus = lastLinkRotation(spec, minus);
      numeric.block<3, 1>(3, i) = vee((r_plus - r_minus) / (2 * h) * rotation.transpose());
    }
    EXPECT_TRUE(gravcomp_test::matricesAgree(jacobian, numeric, 1e-7));
  }
}

TYPED_TEST(KinematicsBySize, ToolJacobianMatchesFiniteDifferences) {
  jacobianMatchesFiniteDifferences<TypeParam::kN>(TypeParam::kSeed + 500, TypeParam::kLinks);
}

TEST(Kinematics, BadInputIsReported) {
  RandomChainGenerator random(2800);
  const gravcomp::ChainSpec spec = random.chain(5);
  const Chain<double, Dynamic> chain(spec);
  Workspace<double, Dynamic> ws(chain);
  EXPECT_EQ(gravcomp::forwardKinematics(chain, ws, Eigen::VectorXd::Zero(4)), Status::SizeMismatch);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
  q[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(gravcomp::forwardKinematics(chain, ws, q), Status::NonFiniteInput);
  Chain<double, Dynamic>::Jacobian wrong(6, 4);
  EXPECT_EQ(gravcomp::toolJacobian(chain, ws, wrong), Status::SizeMismatch);
}

}  // namespace
