// forwardKinematics(), linkPose(), toolPosition() against the test's own 4x4 forward kinematics;
// toolJacobian() against fourth-order central differences, in long double, of that kinematics'
// tool position (linear rows) and last link rotation (angular rows: dR/dq_i R^T = [w_i]x).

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
      EXPECT_TRUE(gravcomp_test::matricesAgree(ws.R_BJ[static_cast<std::size_t>(i)].col(2), axis, 1e-12)) << i;
      EXPECT_TRUE(gravcomp_test::matricesAgree(ws.p_BJo_B[static_cast<std::size_t>(i)], x.topRightCorner<3, 1>(), 1e-12)) << i;
      EXPECT_NEAR(ws.R_BJ[static_cast<std::size_t>(i)].determinant(), 1.0, 1e-12) << i;
    }
  }
}

using LongVec = gravcomp_test::VecX<long double>;
using LongVec3 = gravcomp_test::Vec3<long double>;
using LongMat3 = gravcomp_test::Mat3<long double>;

LongMat3 lastLinkRotation(const gravcomp::ChainSpec& spec, const LongVec& q) {
  return gravcomp_test::linkTransforms<long double>(spec, q).back().topLeftCorner<3, 3>();
}

LongVec3 vee(const LongMat3& skew) {
  return 0.5L * LongVec3(skew(2, 1) - skew(1, 2), skew(0, 2) - skew(2, 0), skew(1, 0) - skew(0, 1));
}

// d f / d q_i by the fourth-order central difference in long double, step h.
template <typename F>
auto derivative(const F& f, const LongVec& q, Eigen::Index i, long double h) {
  const auto at = [&](long double offset) {
    LongVec shifted = q;
    shifted[i] += offset;
    return f(shifted);
  };
  return ((8.0L * (at(h) - at(-h)) - (at(2.0L * h) - at(-2.0L * h))) / (12.0L * h)).eval();
}

// Both row blocks from the test's own forward kinematics in long double (h = 1e-3): the stencil's
// truncation (h^4 / 30 of the fifth derivative) and rounding (1e-19 / h) are below 1e-13 of the
// chains' lengths, so 1e-12 relative tests the library's double Jacobian itself.
template <int N>
void jacobianMatchesFiniteDifferences(std::uint64_t first_seed, int n) {
  const long double h = 1e-3L;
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

    const LongVec q_long = q.cast<long double>();
    const LongMat3 rotation = lastLinkRotation(spec, q_long);
    Eigen::Matrix<long double, 6, Eigen::Dynamic> numeric(6, n);
    for (int i = 0; i < n; ++i) {
      numeric.block<3, 1>(0, i) = derivative([&](const LongVec& x) { return gravcomp_test::toolPoint<long double>(spec, x); }, q_long, i, h);
      numeric.block<3, 1>(3, i) = vee(derivative([&](const LongVec& x) { return lastLinkRotation(spec, x); }, q_long, i, h) * rotation.transpose());
    }
    EXPECT_TRUE(gravcomp_test::matricesAgree(jacobian, numeric, 1e-12));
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

// The readers after forwardKinematics() check what they index: a workspace of another chain's
// size or a link index outside 0..n-1 gives NaN (or a status), never a read past the end.
TEST(Kinematics, ReadersRefuseAWorkspaceOfAnotherSizeOrABadIndex) {
  RandomChainGenerator random(2810);
  const Chain<double, Dynamic> chain(random.chain(5));
  Workspace<double, Dynamic> ws(chain);
  ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, Eigen::VectorXd::Zero(5)), Status::Ok);
  EXPECT_TRUE(gravcomp::linkPose(chain, ws, 4).matrix().allFinite());
  for (int bad : {-1, 5, 1000}) EXPECT_TRUE(gravcomp::linkPose(chain, ws, bad).matrix().array().isNaN().all()) << bad;

  const Chain<double, Dynamic> shorter(random.chain(3));
  Workspace<double, Dynamic> small(shorter);
  EXPECT_TRUE(gravcomp::toolPosition(chain, small).array().isNaN().all());
  EXPECT_TRUE(gravcomp::linkPose(chain, small, 0).matrix().array().isNaN().all());
  Chain<double, Dynamic>::Jacobian jacobian = Chain<double, Dynamic>::Jacobian::Ones(6, 5);
  EXPECT_EQ(gravcomp::toolJacobian(chain, small, jacobian), Status::SizeMismatch);
  EXPECT_EQ(jacobian.cwiseAbs().maxCoeff(), 0.0) << "a right-width Jacobian is zeroed with the status";
  Workspace<double, Dynamic> empty;
  EXPECT_TRUE(gravcomp::toolPosition(chain, empty).array().isNaN().all());
  EXPECT_EQ(gravcomp::toolJacobian(chain, empty, jacobian), Status::SizeMismatch);
}

}  // namespace
