// G(q, g_B) = +dV/dq, V(q) = -sum_j m_j (g_B . r_j(q)), with r_j from the test's own forward
// kinematics (reference_model.hpp) and dV/dq by fourth-order central differences in long double.
// To 1e-10 relative: the stencil's truncation (h^4 / 30 of V's fifth derivative, h = 1e-3) and
// its rounding (long double's 1e-19 over h) are far below that; what remains is double rounding
// in the library.
// The sign is the point: the compensation is the opposite of the gravity load, which is -dV/dq.

#include <cstdint>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "reference_model.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp_test::RandomChainGenerator;
using LongVec = gravcomp_test::VecX<long double>;
using LongVec3 = gravcomp_test::Vec3<long double>;

class PotentialEnergyGradient : public ::testing::TestWithParam<int> {};

TEST_P(PotentialEnergyGradient, CompensationIsPlusTheGradient) {
  const int n = GetParam();
  const int chains = n <= 8 ? 30 : (n <= 20 ? 12 : 4);
  for (int trial = 0; trial < chains; ++trial) {
    const std::uint64_t seed = 1000u * static_cast<std::uint64_t>(n) + static_cast<std::uint64_t>(trial);
    SCOPED_TRACE(::testing::Message() << "seed " << seed << ", N = " << n);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = random.chain(n);
    const Chain<double, Dynamic> chain(spec);
    gravcomp::Workspace<double, Dynamic> ws(chain);
    Eigen::VectorXd tau(n);
    for (int pose = 0; pose < 3; ++pose) {
      const Eigen::VectorXd q = random.jointPositions(spec);
      const Eigen::Vector3d g = random.gravity();
      ASSERT_EQ(gravcomp::compensation(chain, ws, q, g, tau), gravcomp::Status::Ok);
      const LongVec gradient = gravcomp_test::potentialGradient<long double>(
          spec, q.cast<long double>(), g.cast<long double>(), 1e-3L);
      EXPECT_TRUE(gravcomp_test::torquesAgree(tau, gradient, 1e-10)) << "pose " << pose;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(RandomChains, PotentialEnergyGradient, ::testing::Values(1, 2, 3, 5, 8, 13, 20, 50),
                         [](const ::testing::TestParamInfo<int>& info) { return "N" + std::to_string(info.param); });

// The sign on its own, with nothing random: a horizontal pendulum under gravity -z, COM along +x,
// axis +y. Rotating about +y by a small positive angle moves the COM down (x -> -z), so V decreases:
// dV/dq < 0 and the actuator must hold with negative torque.
TEST(PotentialEnergySign, HorizontalPendulumAboutY) {
  gravcomp::ChainSpec spec;
  gravcomp::JointSpec j;
  j.axis = Eigen::Vector3d::UnitY();
  j.link.mass = 1.0;
  j.link.com = Eigen::Vector3d(0.5, 0, 0);
  spec.joints.push_back(j);
  const Chain<double, Dynamic> chain(spec);
  gravcomp::Workspace<double, Dynamic> ws(chain);
  Eigen::VectorXd tau(1);
  const Eigen::Vector3d g(0, 0, -9.81);
  ASSERT_EQ(gravcomp::compensation(chain, ws, Eigen::VectorXd::Zero(1), g, tau), gravcomp::Status::Ok);
  const LongVec gradient =
      gravcomp_test::potentialGradient<long double>(spec, LongVec::Zero(1), g.cast<long double>(), 1e-3L);
  EXPECT_LT(gradient[0], 0.0L);
  EXPECT_NEAR(tau[0], -0.5 * 9.81, 1e-12);
  EXPECT_NEAR(tau[0], static_cast<double>(gradient[0]), 1e-9);
}

}  // namespace
