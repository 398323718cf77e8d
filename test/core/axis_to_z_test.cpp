// rotationTakingAxisToZ(): a proper rotation taking the unit axis onto +z, for random axes, the
// signed coordinate axes (exact) and axes within a hair of +-z.

#include <cmath>
#include <cstdint>
#include <initializer_list>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "reference_model.hpp"
#include "torque_compare.hpp"

namespace {

void expectTakesAxisToZ(const Eigen::Vector3d& axis, double tolerance) {
  const Eigen::Vector3d unit = axis.normalized();
  const Eigen::Matrix3d r = gravcomp::rotationTakingAxisToZ(unit);
  EXPECT_TRUE(gravcomp_test::matricesAgree(r * unit, Eigen::Vector3d::UnitZ(), tolerance)) << "axis " << axis.transpose();
  EXPECT_TRUE(gravcomp_test::matricesAgree(r.transpose() * r, Eigen::Matrix3d::Identity(), 1e-14)) << axis.transpose();
  EXPECT_NEAR(r.determinant(), 1.0, 1e-14) << axis.transpose();
}

TEST(AxisToZ, RandomAxes) {
  gravcomp_test::RandomChainGenerator random(8000);
  for (int k = 0; k < 200; ++k) {
    SCOPED_TRACE(::testing::Message() << "seed 8000, draw " << k);
    expectTakesAxisToZ(random.direction(), 1e-15);
  }
}

TEST(AxisToZ, CoordinateAxesExactly) {
  for (int i = 0; i < 3; ++i)
    for (double sign : {1.0, -1.0}) {
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();
      axis[i] = sign;
      const Eigen::Matrix3d r = gravcomp::rotationTakingAxisToZ(axis);
      EXPECT_EQ(r * axis, Eigen::Vector3d::UnitZ()) << axis.transpose();
      expectTakesAxisToZ(axis, 0.0);
    }
}

void expectNearlyZAxesTakenToZ(std::initializer_list<double> angles) {
  for (double angle : angles) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d axis(std::sin(angle), 0.0, sign * std::cos(angle));
      SCOPED_TRACE(::testing::Message() << "angle " << angle << " from " << (sign > 0 ? "+z" : "-z"));
      expectTakesAxisToZ(axis, 1e-15);
    }
  }
}

// Axes a small angle away from +z or -z: the result must still take the axis to z to rounding.
TEST(AxisToZ, NearlyAlongZ) { expectNearlyZAxesTakenToZ({1e-2, 1e-3, 1e-5, 1e-6, 1e-7}); }

// Within 50 nanoradians of z the rotation must still take the axis exactly to z (once a bug:
// such axes were snapped to z, missing it by the full angle).
TEST(AxisToZ, WithinFiftyNanoradiansOfZ) { expectNearlyZAxesTakenToZ({4e-8, 3e-8, 1e-8, 1e-10, 1e-12}); }

// The compiled chain against the thesis's O(N^2) method (long double) at a few random poses.
void expectChainMatchesSeedMethod(const gravcomp::ChainSpec& spec, gravcomp_test::RandomChainGenerator& random,
                                  unsigned seed) {
  const gravcomp::Chain<double, gravcomp::Dynamic> chain(spec);
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
  Eigen::VectorXd tau(chain.size());
  for (int pose = 0; pose < 5; ++pose) {
    const Eigen::VectorXd q = random.jointPositions(spec);
    const Eigen::Vector3d g = random.gravity();
    ASSERT_EQ(gravcomp::compensation(chain, ws, q, g, tau), gravcomp::Status::Ok);
    EXPECT_TRUE(gravcomp_test::torquesAgree(tau, gravcomp_test::seedCompensation<long double>(
                                                     spec, q.cast<long double>(), g.cast<long double>()),
                                            1e-9))
        << "seed " << seed << ", pose " << pose;
  }
}

// The same at the chain level: joint axes 3.6e-8 rad off z give the torques of those axes, to the
// 1e-9 of docs/design.md §2 (the snapping bug gave ~1e-7).
TEST(AxisToZ, NearlyZAxisInAChain) {
  gravcomp_test::RandomChainGenerator random(8100);
  gravcomp::ChainSpec spec = random.chain(4);
  for (auto& joint : spec.joints) {
    joint.type = gravcomp::JointType::Revolute;
    joint.axis = Eigen::Vector3d(3e-8, -2e-8, 1.0);
  }
  expectChainMatchesSeedMethod(spec, random, 8100);
}

// Axes 1e-6 rad off z come out right at the chain level too.
TEST(AxisToZ, MicroradianOffZAxisInAChain) {
  gravcomp_test::RandomChainGenerator random(8200);
  gravcomp::ChainSpec spec = random.chain(4);
  for (auto& joint : spec.joints) joint.axis = Eigen::Vector3d(1e-6, 0.0, random.chance(0.5) ? 1.0 : -1.0);
  expectChainMatchesSeedMethod(spec, random, 8200);
}

}  // namespace
