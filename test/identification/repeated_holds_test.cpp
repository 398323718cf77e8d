// The rank and the fit do not depend on how often a hold repeats: a million copies of one RAVEN
// pose show rank 3, and a million copies of one pose among a few others fit as the weighted
// least squares of the distinct poses, solved here from the stacked rows by another method.
//
// One pose shows at most n combinations (its regressor has n rows), and exactly n here: row i
// holds link i's parameters, which rows below it do not, and link i's block of row i is not zero
// unless gravity lies along a revolute axis i (or across a prismatic one). So the rank of one
// RAVEN pose, with gravity tilted off every axis, is 3.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include <Eigen/QR>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"
#include "truth_models.hpp"

namespace {

using gravcomp::Status;
using gravcomp::identification::MassIdentifier;
using gravcomp::identification::Result;
using Raven = gravcomp::Chain<double, 3>;

constexpr int kMillion = 1000000;

struct Pose {
  Eigen::Vector3d q, g, tau;
  Eigen::MatrixXd y;  // 3 x 12
};

Pose poseOf(const Raven& chain, const gravcomp::Chain<double, gravcomp::Dynamic>& truth, const Eigen::Vector3d& q,
            const Eigen::Vector3d& g, double torque_error) {
  Pose p{q, g, gravcomp::compensation(truth, q, g), Eigen::MatrixXd(3, 12)};
  p.tau += Eigen::Vector3d::Constant(torque_error);  // holds that disagree, so that weights matter
  gravcomp::Workspace<double, 3> ws(chain);
  EXPECT_EQ(gravcomp::gravityRegressor(chain, ws, p.q, p.g, p.y), Status::Ok);
  return p;
}

void addCopies(MassIdentifier<3>& identifier, const Pose& p, int copies) {
  for (int k = 0; k < copies; ++k) ASSERT_EQ(identifier.addHoldWithRegressor(p.y, p.g, p.tau), Status::Ok);
}

Raven raven() { return Raven(gravcomp::raven::spec(gravcomp::raven::Arm::Left)); }

TEST(RepeatedHolds, OnePoseShowsRankThreeHoweverOftenItRepeats) {
  const Raven chain = raven();
  gravcomp_test::RandomChainGenerator random(91);
  const gravcomp::Chain<double, gravcomp::Dynamic> truth(gravcomp_test::perturbedSpec(gravcomp::raven::spec(gravcomp::raven::Arm::Left), random));
  const Pose pose = poseOf(chain, truth, Eigen::Vector3d(0.4, 1.6, 0.42), Eigen::Vector3d(1.2, -0.9, -9.7), 0.0);
  MassIdentifier<3> once(chain), often(chain);
  addCopies(once, pose, 1);
  addCopies(often, pose, kMillion);
  const Result a = once.solve(), b = often.solve();
  EXPECT_EQ(a.rank, 3);
  EXPECT_EQ(b.rank, 3);
  EXPECT_EQ(b.holds, kMillion);
  // The same rows, so the same smallest change from nominal.
  EXPECT_LT((b.theta - a.theta).cwiseAbs().maxCoeff(), 1e-9 * a.theta.cwiseAbs().maxCoeff());
  // And the pose is predicted exactly: the fit explains the repeated torque.
  EXPECT_LT((pose.y * b.theta.head(12) - pose.tau).cwiseAbs().maxCoeff(), 1e-9 * pose.tau.cwiseAbs().maxCoeff());
  ASSERT_TRUE(std::isfinite(b.sigma_residual));
  EXPECT_LT(b.sigma_residual, 1e-9 * pose.tau.cwiseAbs().maxCoeff());
}

TEST(RepeatedHolds, AMillionCopiesAmongOthersFitAsTheWeightedDistinctPoses) {
  const Raven chain = raven();
  gravcomp_test::RandomChainGenerator random(92);
  const gravcomp::ChainSpec spec = gravcomp::raven::spec(gravcomp::raven::Arm::Left);
  const gravcomp::Chain<double, gravcomp::Dynamic> truth(gravcomp_test::perturbedSpec(spec, random));
  std::vector<Pose> poses;
  std::vector<double> weights;
  for (int k = 0; k < 6; ++k) {
    Eigen::Vector3d q;
    for (int i = 0; i < 3; ++i) q[i] = gravcomp_test::drawWithin(random, chain.lowerLimits()[i], chain.upperLimits()[i], 2.5);
    poses.push_back(poseOf(chain, truth, q, gravcomp_test::drawGravity(random, 20 * M_PI / 180), 0.01 * random.normal()));
    weights.push_back(k == 0 ? kMillion : 1.0);
  }
  MassIdentifier<3> identifier(chain);
  for (std::size_t k = 0; k < poses.size(); ++k) addCopies(identifier, poses[k], static_cast<int>(weights[k]));
  const Result r = identifier.solve();

  // The weighted problem, stacked and solved by a complete orthogonal decomposition.
  Eigen::MatrixXd stacked(3 * static_cast<Eigen::Index>(poses.size()), 12);
  Eigen::VectorXd rhs(stacked.rows());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const double root = std::sqrt(weights[k]);
    stacked.middleRows(3 * static_cast<Eigen::Index>(k), 3) = root * poses[k].y;
    rhs.segment(3 * static_cast<Eigen::Index>(k), 3) = root * poses[k].tau;
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(stacked);
  cod.setThreshold(1e-9);
  const Eigen::VectorXd reference = cod.solve(rhs);
  EXPECT_EQ(r.rank, static_cast<int>(cod.rank()));
  EXPECT_TRUE(r.fixes.empty());
  // The fitted torques at every pose are unique (whatever the blind directions hold).
  for (const Pose& p : poses) {
    const Eigen::Vector3d fitted = p.y * r.theta.head(12), expected = p.y * reference;
    EXPECT_LT((fitted - expected).cwiseAbs().maxCoeff(), 1e-9 * p.tau.cwiseAbs().maxCoeff()) << fitted.transpose() << " vs " << expected.transpose();
  }
  // The heavy pose is met almost exactly; the others carry the disagreement.
  EXPECT_LT((poses[0].y * r.theta.head(12) - poses[0].tau).cwiseAbs().maxCoeff(), 1e-4);
}

}  // namespace
