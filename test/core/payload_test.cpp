// setPayload(): a point mass on a link must act exactly like that mass merged into the link's own
// MassProperties (total mass, combined COM) with the chain rebuilt; errors leave the chain alone;
// a new payload replaces the old one and clearPayload() restores the bare arm.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "chain_sizes.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::Status;
using gravcomp::Workspace;
using gravcomp_test::RandomChainGenerator;

template <int N>
Eigen::VectorXd compensate(const Chain<double, N>& chain, const Eigen::VectorXd& q, const Eigen::Vector3d& g) {
  Workspace<double, N> ws(chain);
  gravcomp::JointVector<double, N> tau = gravcomp::JointVector<double, N>::Zero(chain.size());
  const gravcomp::JointVector<double, N> q_n = q;
  EXPECT_EQ(gravcomp::compensation(chain, ws, q_n, g, tau), Status::Ok);
  return tau;
}

/// The spec with a point mass merged into link `link`: mass adds, the COM is the mass-weighted mean.
gravcomp::ChainSpec withMergedMass(gravcomp::ChainSpec spec, int link, double mass, const Eigen::Vector3d& com) {
  gravcomp::MassProperties& props = spec.joints[static_cast<std::size_t>(link)].link;
  const double total = props.mass + mass;
  props.com = (props.mass * props.com + mass * com) / total;
  props.mass = total;
  return spec;  // the rotational inertia does not enter G
}

template <int N>
void payloadEqualsMergedMass(std::uint64_t first_seed, int n) {
  for (std::uint64_t seed = first_seed; seed < first_seed + 12; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ", N = " << n);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(n);
    const int link = random.integer(0, n - 1);
    const double mass = random.uniform(0.05, 3.0);
    const Eigen::Vector3d com = random.vector(0.4);
    Chain<double, N> chain(spec);
    ASSERT_EQ(chain.setPayload(link, mass, com), Status::Ok);
    EXPECT_EQ(chain.payloadMass(link), mass);
    const Chain<double, N> merged(withMergedMass(spec, link, mass, com));
    for (int pose = 0; pose < 3; ++pose) {
      const Eigen::VectorXd q = random.jointPositions(spec);
      const Eigen::Vector3d g = random.gravity();
      EXPECT_TRUE(gravcomp_test::torquesAgree(compensate(chain, q, g), compensate(merged, q, g), 1e-12))
          << "payload on link " << link;
    }
  }
}

template <typename Size>
class PayloadBySize : public ::testing::Test {};
TYPED_TEST_SUITE(PayloadBySize, gravcomp_test::CompiledSizes, gravcomp_test::ChainSizeName);

TYPED_TEST(PayloadBySize, EqualsMassMergedIntoTheLink) { payloadEqualsMergedMass<TypeParam::kN>(TypeParam::kSeed, TypeParam::kLinks); }

// A payload on a massless link: the merged COM is the payload's own.
TEST(Payload, OnAMasslessLink) {
  gravcomp_test::RandomChainOptions options;
  options.massless_fraction = 1.0;
  RandomChainGenerator random(1500);
  const gravcomp::ChainSpec spec = random.chain(4, options);
  Chain<double, Dynamic> chain(spec);
  const Eigen::Vector3d com(0.1, -0.2, 0.05);
  ASSERT_EQ(chain.setPayload(2, 1.5, com), Status::Ok);
  const Chain<double, Dynamic> merged(withMergedMass(spec, 2, 1.5, com));
  const Eigen::VectorXd q = random.jointPositions(spec);
  const Eigen::Vector3d g = random.gravity();
  EXPECT_TRUE(gravcomp_test::torquesAgree(compensate(chain, q, g), compensate(merged, q, g), 1e-12));
  ASSERT_EQ(chain.clearPayload(2), Status::Ok);
  EXPECT_EQ(compensate(chain, q, g), Eigen::VectorXd::Zero(4));
}

/// Six point masses m/6 at c +- a_k e_k along the principal axes reproduce a link's mass, COM and
/// rotational inertia (a_k^2 = 3 S_kk / m from the second moments S_kk = (tr I / 2) - I_kk).
std::vector<std::pair<double, Eigen::Vector3d>> pointMasses(const gravcomp::MassProperties& link) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(link.inertia);
  const Eigen::Vector3d moments = eigen.eigenvalues();
  std::vector<std::pair<double, Eigen::Vector3d>> points;
  for (int k = 0; k < 3; ++k) {
    const double second = std::max(0.0, 0.5 * moments.sum() - moments[k]);
    const Eigen::Vector3d offset = std::sqrt(3.0 * second / link.mass) * eigen.eigenvectors().col(k);
    points.emplace_back(link.mass / 6, link.com + offset);
    points.emplace_back(link.mass / 6, link.com - offset);
  }
  return points;
}

// The link-plus-payload body (centerOfMass(), inertia()) against the same body summed as point masses.
TEST(Payload, CombinedBodyMatchesPointMassSum) {
  for (std::uint64_t seed = 1900; seed < 1910; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    gravcomp_test::RandomChainOptions options;
    options.massless_fraction = 0.0;
    const gravcomp::ChainSpec spec = random.chain(3, options);
    Chain<double, Dynamic> chain(spec);
    const int link = random.integer(0, 2);
    const double mass = random.uniform(0.1, 2.0);
    const Eigen::Vector3d com = random.vector(0.4);
    ASSERT_EQ(chain.setPayload(link, mass, com), Status::Ok);

    auto points = pointMasses(spec.joints[static_cast<std::size_t>(link)].link);
    points.emplace_back(mass, com);
    double total = 0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    for (const auto& [m, r] : points) {
      total += m;
      moment += m * r;
    }
    const Eigen::Vector3d center = moment / total;
    Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
    for (const auto& [m, r] : points) {
      const Eigen::Vector3d d = r - center;
      inertia += m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    // The chain keeps them in its joint frame J_i; linkRotation(i) takes link-frame vectors there.
    const Eigen::Matrix3d r_jl = chain.linkRotation(link);
    EXPECT_NEAR(chain.mass(link), total, 1e-12);
    EXPECT_TRUE(gravcomp_test::matricesAgree(r_jl.transpose() * chain.centerOfMass(link), center, 1e-12));
    EXPECT_TRUE(gravcomp_test::matricesAgree(r_jl.transpose() * chain.inertia(link) * r_jl, inertia, 1e-12));
  }
}

TEST(Payload, ReplacedNotAccumulated) {
  RandomChainGenerator random(1600);
  const gravcomp::ChainSpec spec = random.chain(6);
  Chain<double, Dynamic> chain(spec);
  ASSERT_EQ(chain.setPayload(4, 2.0, Eigen::Vector3d(0.3, 0, 0)), Status::Ok);
  ASSERT_EQ(chain.setPayload(4, 0.5, Eigen::Vector3d(0, 0.1, -0.2)), Status::Ok);
  EXPECT_EQ(chain.payloadMass(4), 0.5);
  const Chain<double, Dynamic> merged(withMergedMass(spec, 4, 0.5, Eigen::Vector3d(0, 0.1, -0.2)));
  const Eigen::VectorXd q = random.jointPositions(spec);
  const Eigen::Vector3d g = random.gravity();
  EXPECT_TRUE(gravcomp_test::torquesAgree(compensate(chain, q, g), compensate(merged, q, g), 1e-12));
}

TEST(Payload, ClearedRestoresTheBareArm) {
  RandomChainGenerator random(1700);
  const gravcomp::ChainSpec spec = random.chain(5);
  const Chain<double, Dynamic> bare(spec);
  Chain<double, Dynamic> chain(spec);
  const Eigen::VectorXd q = random.jointPositions(spec);
  const Eigen::Vector3d g = random.gravity();
  ASSERT_EQ(chain.setPayload(1, 1.0, Eigen::Vector3d(0.2, 0.2, 0.2)), Status::Ok);
  ASSERT_EQ(chain.setPayload(4, 2.0, Eigen::Vector3d(-0.1, 0.0, 0.3)), Status::Ok);
  EXPECT_FALSE(gravcomp_test::torquesAgree(compensate(chain, q, g), compensate(bare, q, g), 1e-6));
  ASSERT_EQ(chain.clearPayload(1), Status::Ok);
  ASSERT_EQ(chain.setPayload(4, 0.0, Eigen::Vector3d(5, 5, 5)), Status::Ok);  // mass 0 removes it too
  EXPECT_EQ(chain.payloadMass(1), 0.0);
  EXPECT_EQ(chain.payloadMass(4), 0.0);
  EXPECT_TRUE(gravcomp_test::torquesAgree(compensate(chain, q, g), compensate(bare, q, g), 1e-14));
}

TEST(Payload, ErrorsLeaveTheChainUnchanged) {
  RandomChainGenerator random(1800);
  const gravcomp::ChainSpec spec = random.chain(4);
  Chain<double, Dynamic> chain(spec);
  ASSERT_EQ(chain.setPayload(3, 0.7, Eigen::Vector3d(0.1, 0.0, 0.0)), Status::Ok);
  const Eigen::VectorXd q = random.jointPositions(spec);
  const Eigen::Vector3d g = random.gravity();
  const Eigen::VectorXd before = compensate(chain, q, g);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  EXPECT_EQ(chain.setPayload(-1, 1.0, Eigen::Vector3d::Zero()), Status::BadIndex);
  EXPECT_EQ(chain.setPayload(4, 1.0, Eigen::Vector3d::Zero()), Status::BadIndex);
  EXPECT_EQ(chain.clearPayload(7), Status::BadIndex);
  EXPECT_EQ(chain.setPayload(3, -0.1, Eigen::Vector3d::Zero()), Status::BadValue);
  EXPECT_EQ(chain.setPayload(3, nan, Eigen::Vector3d::Zero()), Status::BadValue);
  EXPECT_EQ(chain.setPayload(3, inf, Eigen::Vector3d::Zero()), Status::BadValue);
  EXPECT_EQ(chain.setPayload(3, 1.0, Eigen::Vector3d(0, nan, 0)), Status::BadValue);
  EXPECT_EQ(chain.setPayload(3, 1.0, Eigen::Vector3d(inf, 0, 0)), Status::BadValue);
  EXPECT_EQ(chain.setPayload(0, -2.0, Eigen::Vector3d::Zero()), Status::BadValue);

  EXPECT_EQ(chain.payloadMass(3), 0.7);
  EXPECT_EQ(chain.payloadMass(0), 0.0);
  EXPECT_EQ(compensate(chain, q, g), before);  // bit for bit
}

}  // namespace
