// Structural properties of G(q, g_B) on random chains: linearity in g, invariance under moving the
// base, fixed N against Dynamic (instantiated and non-instantiated N), float against double, and
// compensationFromPoses() against compensation().

#include <cstdint>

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
Eigen::VectorXd compensateFixed(const gravcomp::ChainSpec& spec, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  const Chain<double, N> chain(spec);
  Workspace<double, N> ws(chain);
  gravcomp::JointVector<double, N> tau;
  const gravcomp::JointVector<double, N> q_fixed = q;
  EXPECT_EQ(gravcomp::compensation(chain, ws, q_fixed, g, tau), Status::Ok);
  // The convenience overload (no workspace) gives the same.
  EXPECT_EQ(gravcomp::compensation(chain, q_fixed, g), tau);
  return tau;
}

Eigen::VectorXd compensateDynamic(const gravcomp::ChainSpec& spec, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  const Chain<double, Dynamic> chain(spec);
  Workspace<double, Dynamic> ws(chain);
  Eigen::VectorXd tau(chain.size());
  EXPECT_EQ(gravcomp::compensation(chain, ws, q, g, tau), Status::Ok);
  return tau;
}

TEST(CompensationProperties, LinearInGravity) {
  for (std::uint64_t seed = 500; seed < 520; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(random.integer(1, 15));
    const Eigen::VectorXd q = random.jointPositions(spec);
    const Eigen::Vector3d g1 = random.gravity(), g2 = random.gravity();
    const double a = random.uniform(-3, 3), b = random.uniform(-3, 3);
    const Eigen::VectorXd combined = compensateDynamic(spec, q, a * g1 + b * g2);
    const Eigen::VectorXd superposed = a * compensateDynamic(spec, q, g1) + b * compensateDynamic(spec, q, g2);
    EXPECT_TRUE(gravcomp_test::torquesAgree(combined, superposed, 1e-12));
  }
}

// Turning the whole robot by R_WB and offsetting it (a new first placement) under world gravity g_W
// is the same as the original robot under g_B = R_WB^T g_W: what a tilted base's sensor reports.
TEST(CompensationProperties, InvariantUnderMovingTheBase) {
  for (std::uint64_t seed = 600; seed < 615; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(random.integer(1, 12));
    const Eigen::Matrix3d rotation_world_base = random.rotation();
    const Eigen::Vector3d offset = random.vector(2.0);
    gravcomp::ChainSpec moved = spec;
    moved.joints[0].rotation = rotation_world_base * spec.joints[0].rotation;
    moved.joints[0].position = rotation_world_base * spec.joints[0].position + offset;
    const Eigen::VectorXd q = random.jointPositions(spec);
    const Eigen::Vector3d g_world(0, 0, -9.81);
    EXPECT_TRUE(gravcomp_test::torquesAgree(compensateDynamic(moved, q, g_world),
                                            compensateDynamic(spec, q, rotation_world_base.transpose() * g_world),
                                            1e-12));
  }
}

template <int N>
void fixedAgainstDynamic(std::uint64_t first_seed) {
  for (std::uint64_t seed = first_seed; seed < first_seed + 10; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ", N = " << N);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(N);
    const Eigen::VectorXd q = random.jointPositions(spec);
    const Eigen::Vector3d g = random.gravity();
    EXPECT_TRUE(gravcomp_test::torquesAgree(compensateFixed<N>(spec, q, g), compensateDynamic(spec, q, g), 1e-13));
  }
}

// 3 and 7 are compiled into the library; 4 and 12 instantiate the header templates here.
template <typename Size>
class FixedSize : public ::testing::Test {};
using FixedSizes = ::testing::Types<gravcomp_test::ChainSize<3>, gravcomp_test::ChainSize<4>, gravcomp_test::ChainSize<7>,
                                    gravcomp_test::ChainSize<12>>;
TYPED_TEST_SUITE(FixedSize, FixedSizes, gravcomp_test::ChainSizeName);

TYPED_TEST(FixedSize, MatchesDynamic) { fixedAgainstDynamic<TypeParam::kN>(TypeParam::kSeed); }

// Float: each operation rounds at ~6e-8; a few-link chain stays within ~1e-5 of the double result.
TEST(CompensationProperties, FloatMatchesDouble) {
  for (std::uint64_t seed = 800; seed < 830; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(3);
    const Eigen::VectorXd q = random.jointPositions(spec);
    const Eigen::Vector3d g = random.gravity();
    const Chain<float, 3> chain(spec);
    Workspace<float, 3> ws(chain);
    Eigen::Vector3f tau;
    ASSERT_EQ(gravcomp::compensation(chain, ws, Eigen::Vector3f(q.cast<float>()), Eigen::Vector3f(g.cast<float>()), tau),
              Status::Ok);
    EXPECT_TRUE(gravcomp_test::torquesAgree(tau, gravcomp_test::seedCompensation<double>(spec, q, g), 2e-5));
  }
}

template <typename Scalar, int N>
void fromPosesMatches(const gravcomp::ChainSpec& spec, const Eigen::VectorXd& q_double, const Eigen::Vector3d& g_double,
                      double tolerance) {
  using Vec = gravcomp::JointVector<Scalar, N>;
  using Isometry = typename Chain<Scalar, N>::Isometry;
  const Chain<Scalar, N> chain(spec);
  Workspace<Scalar, N> ws(chain);
  const Vec q = q_double.cast<Scalar>();
  const gravcomp::Vector3<Scalar> g = g_double.cast<Scalar>();
  Vec direct = Vec::Zero(chain.size()), from_poses = direct, from_reference_poses = direct;
  ASSERT_EQ(gravcomp::compensation(chain, ws, q, g, direct), Status::Ok);

  gravcomp::detail::PerJoint<Isometry, N> poses{};
  gravcomp::detail::sizePerJoint<Isometry, N>(poses, chain.size());
  ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, q), Status::Ok);
  EXPECT_EQ(gravcomp::linkPoses(chain, ws, poses), gravcomp::Status::Ok);
  ASSERT_EQ(gravcomp::compensationFromPoses(chain, poses, g, from_poses), Status::Ok);
  EXPECT_TRUE(gravcomp_test::torquesAgree(from_poses, direct, tolerance));

  // Poses from the test's own kinematics: compensationFromPoses() takes X_B_Li in the user's frames.
  const auto reference = gravcomp_test::linkTransforms<double>(spec, q_double);
  for (int i = 0; i < chain.size(); ++i) poses[i] = Isometry(reference[static_cast<std::size_t>(i)].cast<Scalar>());
  ASSERT_EQ(gravcomp::compensationFromPoses(chain, poses, g, from_reference_poses), Status::Ok);
  EXPECT_TRUE(gravcomp_test::torquesAgree(from_reference_poses, direct, tolerance));
}

TEST(CompensationProperties, FromPosesMatchesCompensation) {
  for (std::uint64_t seed = 900; seed < 920; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec7 = random.chain(7);
    const Eigen::VectorXd q7 = random.jointPositions(spec7);
    const Eigen::Vector3d g7 = random.gravity();
    fromPosesMatches<double, 7>(spec7, q7, g7, 1e-12);
    fromPosesMatches<double, Dynamic>(spec7, q7, g7, 1e-12);
    const gravcomp::ChainSpec spec3 = random.chain(3);
    const Eigen::VectorXd q3 = random.jointPositions(spec3);
    const Eigen::Vector3d g3 = random.gravity();
    fromPosesMatches<double, 3>(spec3, q3, g3, 1e-12);
    fromPosesMatches<float, 3>(spec3, q3, g3, 2e-5);
    const gravcomp::ChainSpec spec20 = random.chain(20);
    fromPosesMatches<double, Dynamic>(spec20, random.jointPositions(spec20), random.gravity(), 1e-11);
  }
}

}  // namespace
