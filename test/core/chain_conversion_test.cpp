// Chain<double, Dynamic>(const Chain<double, N>&): a fixed-size chain handed to the layers that
// take a Dynamic one. It is explicit, and the copy gives the torques of the fixed chain it came
// from, with that chain's payload and folded joint positions, and the same kinematics; both agree
// with the thesis's O(N^2) method (reference_model.hpp) where no payload is set.

#include <cstdint>
#include <type_traits>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "reference_model.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::Status;

static_assert(std::is_constructible_v<Chain<double, Dynamic>, const Chain<double, 6>&>);
static_assert(!std::is_convertible_v<const Chain<double, 6>&, Chain<double, Dynamic>>, "explicit: no silent copies");
static_assert(!std::is_constructible_v<Chain<double, 6>, const Chain<double, 3>&>, "only to Dynamic");

// One folded arm on link 2 with a mimic follower, so the copy must carry the folded bodies too.
gravcomp::ChainSpec withAFoldedArm(gravcomp::ChainSpec spec) {
  gravcomp::FoldedJointSpec arm;
  arm.name = "folded";
  arm.chain_link = 2;
  arm.position = Eigen::Vector3d(0.1, -0.05, 0.2);
  arm.axis = Eigen::Vector3d(0.3, 1.0, -0.2);
  arm.link.mass = 0.8;
  arm.link.com = Eigen::Vector3d(0.15, 0.02, 0.0);
  spec.folded.push_back(arm);
  gravcomp::FoldedJointSpec hand = arm;
  hand.name = "follower";
  hand.parent = 0;
  hand.mimic_of = 0;
  hand.multiplier = -0.5;
  hand.link.mass = 0.3;
  spec.folded.push_back(hand);
  return spec;
}

TEST(ChainConversion, ADynamicCopyOfASixJointChainGivesItsTorques) {
  for (std::uint64_t seed = 4100; seed < 4110; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    gravcomp_test::RandomChainGenerator random(seed);
    const gravcomp::ChainSpec bare = random.chain(6);
    const Eigen::VectorXd q = random.jointPositions(bare);
    const Eigen::Vector3d g = random.gravity();
    // The bare chain against the independent reference (it knows no folded joints or payloads).
    const Chain<double, Dynamic> bare_copy{Chain<double, 6>(bare)};
    EXPECT_TRUE(gravcomp_test::torquesAgree(gravcomp::compensation(bare_copy, q, g), gravcomp_test::seedCompensation<double>(bare, q, g), 1e-12));
    // With a folded arm, a payload and the arm moved after construction: the copy takes them as they are.
    const gravcomp::ChainSpec spec = withAFoldedArm(bare);
    Chain<double, 6> fixed(spec);
    const Chain<double, Dynamic> plain(fixed);
    ASSERT_EQ(fixed.setPayload(4, 1.3, Eigen::Vector3d(0.02, 0.1, -0.05)), Status::Ok);
    ASSERT_EQ(fixed.setFoldedJoint("folded", 0.9), Status::Ok);
    const Chain<double, Dynamic> copy(fixed);
    ASSERT_EQ(copy.size(), 6);
    EXPECT_EQ(copy.jointNames(), fixed.jointNames());
    EXPECT_EQ(copy.foldedCount(), 2);
    EXPECT_EQ(copy.foldedValue(1), -0.45);
    EXPECT_EQ(copy.payloadMass(4), 1.3);
    const gravcomp::JointVector<double, 6> q6 = q;
    const Eigen::VectorXd from_fixed = gravcomp::compensation(fixed, q6, g);
    EXPECT_TRUE(gravcomp_test::torquesAgree(gravcomp::compensation(copy, q, g), from_fixed, 1e-13));
    EXPECT_FALSE(gravcomp_test::torquesAgree(gravcomp::compensation(plain, q, g), from_fixed, 1e-6)) << "the payload changed something";
    // The copy is its own: moving the folded joint on it leaves the fixed chain alone, and back.
    Chain<double, Dynamic> moved(fixed);
    ASSERT_EQ(moved.setFoldedJoint("folded", 0.0), Status::Ok);
    EXPECT_EQ(fixed.foldedValue(0), 0.9);
    ASSERT_EQ(moved.setFoldedJoint("folded", 0.9), Status::Ok);
    EXPECT_TRUE(gravcomp_test::torquesAgree(gravcomp::compensation(moved, q, g), from_fixed, 1e-13));
    // Same kinematics.
    gravcomp::Workspace<double, 6> ws_fixed(fixed);
    gravcomp::Workspace<double, Dynamic> ws_copy(copy);
    ASSERT_EQ(gravcomp::forwardKinematics(fixed, ws_fixed, q6), Status::Ok);
    ASSERT_EQ(gravcomp::forwardKinematics(copy, ws_copy, q), Status::Ok);
    EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::toolPosition(copy, ws_copy), gravcomp::toolPosition(fixed, ws_fixed), 1e-14));
  }
}

TEST(ChainConversion, TheRavenArmReachesTheDynamicLayers) {
  const Chain<double, 3> raven = gravcomp::raven::chain(gravcomp::raven::Arm::Left);
  const Chain<double, Dynamic> dynamic(raven);
  const Eigen::Vector3d q = gravcomp::raven::home(), g(0.4, -1.1, -9.7);
  EXPECT_TRUE(gravcomp_test::torquesAgree(gravcomp::compensation(dynamic, Eigen::VectorXd(q), g),
                                          gravcomp_test::seedCompensation<double>(gravcomp::raven::spec(gravcomp::raven::Arm::Left), q, g), 1e-13));
  EXPECT_EQ(dynamic.baseName(), raven.baseName());
  EXPECT_EQ(dynamic.lowerLimits(), Eigen::VectorXd(raven.lowerLimits()));
  EXPECT_EQ(dynamic.effortLimits(), Eigen::VectorXd(raven.effortLimits()));
}

}  // namespace
