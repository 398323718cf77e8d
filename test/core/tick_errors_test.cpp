// Bad input on the per-tick path: a status says why and the output is zero, never garbage.

#include <limits>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::Status;
using gravcomp::Workspace;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

gravcomp::ChainSpec spec(int n) {
  gravcomp_test::RandomChainGenerator random(6000 + static_cast<unsigned>(n));
  return random.chain(n);
}

TEST(TickErrors, NonFiniteJointPositionsFixed) {
  const Chain<double, 7> chain(spec(7));
  Workspace<double, 7> ws(chain);
  for (double bad : {kNaN, kInf, -kInf}) {
    for (int i = 0; i < 7; ++i) {
      gravcomp::JointVector<double, 7> q = gravcomp::JointVector<double, 7>::Constant(0.3);
      q[i] = bad;
      gravcomp::JointVector<double, 7> tau = gravcomp::JointVector<double, 7>::Constant(42.0);
      EXPECT_EQ(gravcomp::compensation(chain, ws, q, Eigen::Vector3d(0, 0, -9.81), tau), Status::NonFiniteInput) << i;
      EXPECT_EQ(tau, (gravcomp::JointVector<double, 7>::Zero())) << i;
    }
  }
}

TEST(TickErrors, NonFiniteGravity) {
  const Chain<double, 3> chain(spec(3));
  Workspace<double, 3> ws(chain);
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d g(0, 0, -9.81);
    g[axis] = kNaN;
    Eigen::Vector3d tau = Eigen::Vector3d::Constant(42.0);
    EXPECT_EQ(gravcomp::compensation(chain, ws, Eigen::Vector3d(0.1, 0.2, 0.3), g, tau), Status::NonFiniteInput);
    EXPECT_EQ(tau, Eigen::Vector3d::Zero());
    g[axis] = kInf;
    tau.setConstant(42.0);
    EXPECT_EQ(gravcomp::compensation(chain, ws, Eigen::Vector3d(0.1, 0.2, 0.3), g, tau), Status::NonFiniteInput);
    EXPECT_EQ(tau, Eigen::Vector3d::Zero());
  }
}

TEST(TickErrors, NonFiniteInputDynamicAndFloat) {
  const Chain<double, Dynamic> chain(spec(5));
  Workspace<double, Dynamic> ws(chain);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(5), tau = Eigen::VectorXd::Constant(5, 42.0);
  q[4] = kNaN;
  EXPECT_EQ(gravcomp::compensation(chain, ws, q, Eigen::Vector3d(0, 0, -9.81), tau), Status::NonFiniteInput);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(5));

  const Chain<float, 3> chain_f(spec(3));
  Workspace<float, 3> ws_f(chain_f);
  Eigen::Vector3f tau_f = Eigen::Vector3f::Constant(42.0f);
  EXPECT_EQ(gravcomp::compensation(chain_f, ws_f, Eigen::Vector3f(0, std::numeric_limits<float>::quiet_NaN(), 0),
                                   Eigen::Vector3f(0, 0, -9.81f), tau_f),
            Status::NonFiniteInput);
  EXPECT_EQ(tau_f, Eigen::Vector3f::Zero());
}

TEST(TickErrors, WrongSizeDynamic) {
  const Chain<double, Dynamic> chain(spec(5));
  Workspace<double, Dynamic> ws(chain);
  const Eigen::Vector3d g(0, 0, -9.81);
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(5, 42.0);
  EXPECT_EQ(gravcomp::compensation(chain, ws, Eigen::VectorXd::Zero(4), g, tau), Status::SizeMismatch);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(5));
  tau.setConstant(42.0);
  EXPECT_EQ(gravcomp::compensation(chain, ws, Eigen::VectorXd::Zero(6), g, tau), Status::SizeMismatch);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(5));
  Eigen::VectorXd short_tau = Eigen::VectorXd::Constant(4, 42.0);
  EXPECT_EQ(gravcomp::compensation(chain, ws, Eigen::VectorXd::Zero(5), g, short_tau), Status::SizeMismatch);
  EXPECT_EQ(short_tau, Eigen::VectorXd::Constant(4, 42.0));  // a wrong-size output is left alone
  // A workspace built for another chain.
  const Chain<double, Dynamic> other(spec(6));
  Workspace<double, Dynamic> wrong_ws(other);
  tau.setConstant(42.0);
  EXPECT_EQ(gravcomp::compensation(chain, wrong_ws, Eigen::VectorXd::Zero(5), g, tau), Status::SizeMismatch);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(5));
  // A default (empty) workspace.
  Workspace<double, Dynamic> empty_ws;
  tau.setConstant(42.0);
  EXPECT_EQ(gravcomp::compensation(chain, empty_ws, Eigen::VectorXd::Zero(5), g, tau), Status::SizeMismatch);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(5));
}

TEST(TickErrors, FromPosesBadInput) {
  const Chain<double, Dynamic> chain(spec(4));
  Workspace<double, Dynamic> ws(chain);
  std::vector<Chain<double, Dynamic>::Isometry> poses(4);
  ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, Eigen::VectorXd::Zero(4)), Status::Ok);
  std::vector<Chain<double, Dynamic>::Isometry> unsized;
  EXPECT_EQ(gravcomp::linkPoses(chain, ws, unsized), Status::SizeMismatch);  // not a silent no-op
  EXPECT_TRUE(unsized.empty());
  ASSERT_EQ(gravcomp::linkPoses(chain, ws, poses), Status::Ok);
  Eigen::VectorXd tau = Eigen::VectorXd::Constant(4, 42.0);
  EXPECT_EQ(gravcomp::compensationFromPoses(chain, poses, Eigen::Vector3d(kNaN, 0, 0), tau), Status::NonFiniteInput);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(4));
  auto bad = poses;
  bad[2].translation().x() = kInf;
  tau.setConstant(42.0);
  EXPECT_EQ(gravcomp::compensationFromPoses(chain, bad, Eigen::Vector3d(0, 0, -9.81), tau), Status::NonFiniteInput);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(4));
  poses.pop_back();
  tau.setConstant(42.0);
  EXPECT_EQ(gravcomp::compensationFromPoses(chain, poses, Eigen::Vector3d(0, 0, -9.81), tau), Status::SizeMismatch);
  EXPECT_EQ(tau, Eigen::VectorXd::Zero(4));
}

// Finite inputs whose result overflows (2 kg x 1e308 m/s^2) must not come out as Ok with inf.
TEST(TickErrors, OverflowingResult) {
  for (gravcomp::JointType type : {gravcomp::JointType::Revolute, gravcomp::JointType::Prismatic}) {
    gravcomp::ChainSpec one;
    gravcomp::JointSpec joint;
    joint.type = type;
    joint.link.mass = 2.0;
    joint.link.com = Eigen::Vector3d(1.0, 0.0, 0.0);
    one.joints.push_back(joint);
    const Chain<double, Dynamic> chain(one);
    Workspace<double, Dynamic> ws(chain);
    const Eigen::Vector3d huge(0.0, -1e308, -1e308);
    Eigen::VectorXd tau = Eigen::VectorXd::Constant(1, 42.0);
    EXPECT_EQ(gravcomp::compensation(chain, ws, Eigen::VectorXd::Zero(1), huge, tau), Status::NonFiniteResult);
    EXPECT_EQ(tau, Eigen::VectorXd::Zero(1));
    std::vector<Chain<double, Dynamic>::Isometry> poses(1, Chain<double, Dynamic>::Isometry::Identity());
    tau.setConstant(42.0);
    EXPECT_EQ(gravcomp::compensationFromPoses(chain, poses, huge, tau), Status::NonFiniteResult);
    EXPECT_EQ(tau, Eigen::VectorXd::Zero(1));
  }
}

TEST(TickErrors, StatusNames) {
  EXPECT_STREQ(gravcomp::toString(Status::Ok), "ok");
  for (Status s : {Status::SizeMismatch, Status::NonFiniteInput, Status::NonFiniteResult, Status::BadIndex,
                   Status::BadValue}) {
    EXPECT_NE(std::string(gravcomp::toString(s)), "");
    EXPECT_NE(std::string(gravcomp::toString(s)), "ok");
  }
}

}  // namespace
