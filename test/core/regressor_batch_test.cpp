// regressorBatch against gravityRegressor, hold by hold, on every path this CPU has, in double and
// float, with tails, bad holds and bad sizes; and Y * theta = G through it.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/batch.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp/regressor.hpp"
#include "batch_paths.hpp"
#include "random_chain.hpp"

namespace {

using gravcomp::BatchPath;
using gravcomp::Dynamic;
using MatX = Eigen::MatrixXd;

std::vector<BatchPath> pathsHere() { return gravcomp_test::batchPathsHere(); }

void randomHolds(const gravcomp::Chain<double, Dynamic>& chain, long count, std::mt19937_64& rng, MatX& q, Eigen::Matrix3Xd& g) {
  std::uniform_real_distribution<double> angle(-20.0, 20.0), unit(-1.0, 1.0);
  q.resize(chain.size(), count);
  g.resize(3, count);
  for (long k = 0; k < count; ++k) {
    for (int i = 0; i < chain.size(); ++i)
      q(i, k) = chain.jointType(i) == gravcomp::JointType::Revolute ? (k % 11 == 4 ? 3e5 * unit(rng) : angle(rng)) : 0.3 * unit(rng);
    g.col(k) = Eigen::Vector3d(3 * unit(rng), 3 * unit(rng), -9.81 + unit(rng));
  }
}

// gravityRegressor for every hold, side by side as regressorBatch lays them out.
MatX singleRegressors(const gravcomp::Chain<double, Dynamic>& chain, const MatX& q, const Eigen::Matrix3Xd& g) {
  const int n = chain.size(), per_hold = gravcomp::kParametersPerLink * n;
  gravcomp::Workspace<double, Dynamic> ws(chain);
  MatX all(n, per_hold * q.cols());
  MatX y(n, per_hold);
  for (Eigen::Index k = 0; k < q.cols(); ++k) {
    EXPECT_EQ(gravcomp::gravityRegressor(chain, ws, Eigen::VectorXd(q.col(k)), Eigen::Vector3d(g.col(k)), y), gravcomp::Status::Ok);
    all.middleCols(per_hold * k, per_hold) = y;
  }
  return all;
}

TEST(RegressorBatch, EveryPathAgreesWithTheSingleRegressorOnEveryHold) {
  ASSERT_FALSE(pathsHere().empty());
  std::mt19937_64 rng(31);
  gravcomp_test::RandomChainGenerator random(41);
  for (int trial = 0; trial < 40; ++trial) {
    const gravcomp::Chain<double, Dynamic> chain(random.chain(1 + trial % 12));
    const int n = chain.size(), per_hold = gravcomp::kParametersPerLink * n;
    const long count = std::vector<long>{1, 2, 3, 5, 8, 9, 16, 17}[static_cast<std::size_t>(trial % 8)];
    MatX q;
    Eigen::Matrix3Xd g;
    randomHolds(chain, count, rng, q, g);
    const MatX expected = singleRegressors(chain, q, g);
    gravcomp::BatchWorkspace<double> batch(chain);
    for (BatchPath path : pathsHere()) {
      MatX y = MatX::Constant(n, per_hold * count, 7.0);
      ASSERT_EQ(gravcomp::regressorBatch(chain, batch, q, g, y, path), gravcomp::Status::Ok) << gravcomp::batchPathName(path);
      for (long k = 0; k < count; ++k) {
        const MatX got = y.middleCols(per_hold * k, per_hold), want = expected.middleCols(per_hold * k, per_hold);
        const double scale = std::max(1.0, want.cwiseAbs().maxCoeff());
        EXPECT_LT((got - want).cwiseAbs().maxCoeff() / scale, 1e-12)
            << gravcomp::batchPathName(path) << " trial " << trial << " hold " << k;
      }
    }
  }
}

TEST(RegressorBatch, TimesTheMassParametersGivesTheCompensationWithAPayload) {
  std::mt19937_64 rng(32);
  gravcomp_test::RandomChainGenerator random(42);
  gravcomp::ChainSpec spec = random.chain(6);
  gravcomp::Chain<double, Dynamic> chain(spec);
  ASSERT_EQ(chain.setPayload(5, 0.7, Eigen::Vector3d(0.01, -0.02, 0.05)), gravcomp::Status::Ok);
  MatX q;
  Eigen::Matrix3Xd g;
  randomHolds(chain, 13, rng, q, g);
  gravcomp::BatchWorkspace<double> batch(chain);
  const int n = chain.size(), per_hold = gravcomp::kParametersPerLink * n;
  MatX y(n, per_hold * 13), tau(n, 13);
  ASSERT_EQ(gravcomp::regressorBatch(chain, batch, q, g, y), gravcomp::Status::Ok);
  ASSERT_EQ(gravcomp::compensationBatch(chain, batch, q, g, tau), gravcomp::Status::Ok);
  const Eigen::VectorXd theta = gravcomp::massParameters(chain);
  for (long k = 0; k < 13; ++k) {
    const Eigen::VectorXd predicted = y.middleCols(per_hold * k, per_hold) * theta;
    EXPECT_LT((predicted - tau.col(k)).cwiseAbs().maxCoeff(), 1e-11 * std::max(1.0, tau.col(k).cwiseAbs().maxCoeff())) << k;
  }
}

TEST(RegressorBatch, FloatAgreesWithTheDoubleRegressorToFloatPrecision) {
  std::mt19937_64 rng(33);
  gravcomp_test::RandomChainGenerator random(43);
  for (int trial = 0; trial < 12; ++trial) {
    const gravcomp::ChainSpec spec = random.chain(1 + trial % 7);
    const gravcomp::Chain<double, Dynamic> chain(spec);
    const gravcomp::Chain<float, Dynamic> chain_f(spec);
    const int n = chain.size(), per_hold = gravcomp::kParametersPerLink * n;
    const long count = 1 + 2 * trial;
    MatX q;
    Eigen::Matrix3Xd g;
    randomHolds(chain, count, rng, q, g);
    for (long k = 0; k < count; ++k)
      for (int i = 0; i < n; ++i) q(i, k) = std::fmod(q(i, k), 1000.0);  // float's polynomial covers 8000 rad
    const Eigen::MatrixXf qf = q.cast<float>();
    const Eigen::Matrix3Xf gf = g.cast<float>();
    const MatX expected = singleRegressors(chain, qf.cast<double>(), gf.cast<double>());
    gravcomp::BatchWorkspace<float> batch(chain_f);
    for (BatchPath path : pathsHere()) {
      Eigen::MatrixXf y(n, per_hold * count);
      ASSERT_EQ(gravcomp::regressorBatch(chain_f, batch, qf, gf, y, path), gravcomp::Status::Ok);
      const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
      EXPECT_LT((y.cast<double>() - expected).cwiseAbs().maxCoeff() / scale, 2e-4) << gravcomp::batchPathName(path) << " " << trial;
    }
  }
}

TEST(RegressorBatch, ABadHoldGetsAZeroBlockAndTheRestAreComputed) {
  gravcomp_test::RandomChainGenerator random(44);
  const gravcomp::Chain<double, Dynamic> chain(random.chain(4));
  std::mt19937_64 rng(34);
  MatX q;
  Eigen::Matrix3Xd g;
  randomHolds(chain, 7, rng, q, g);
  q(1, 2) = NAN;
  g(2, 5) = -INFINITY;
  const int per_hold = gravcomp::kParametersPerLink * chain.size();
  gravcomp::BatchWorkspace<double> batch(chain);
  MatX y(chain.size(), per_hold * 7);
  EXPECT_EQ(gravcomp::regressorBatch(chain, batch, q, g, y), gravcomp::Status::NonFiniteInput);
  EXPECT_TRUE(y.middleCols(per_hold * 2, per_hold).isZero(0.0));
  EXPECT_TRUE(y.middleCols(per_hold * 5, per_hold).isZero(0.0));
  MatX q_good = q.col(3), single = singleRegressors(chain, q_good, g.col(3));
  EXPECT_LT((y.middleCols(per_hold * 3, per_hold) - single).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(RegressorBatch, WrongSizesAndUnavailablePathsComputeNothing) {
  gravcomp_test::RandomChainGenerator random(45);
  const gravcomp::Chain<double, Dynamic> chain(random.chain(3));
  gravcomp::BatchWorkspace<double> batch(chain);
  MatX q = MatX::Zero(3, 4);
  Eigen::Matrix3Xd g = Eigen::Matrix3Xd::Zero(3, 4);
  MatX y = MatX::Constant(3, 12 * 3, 1.0);  // 3 holds' worth for 4 holds
  EXPECT_EQ(gravcomp::regressorBatch(chain, batch, q, g, y), gravcomp::Status::SizeMismatch);
  EXPECT_TRUE(y.isZero(0.0));
  const gravcomp::Chain<double, Dynamic> other(random.chain(5));
  MatX q5 = MatX::Zero(5, 4), y5(5, 20 * 4);
  EXPECT_EQ(gravcomp::regressorBatch(other, batch, q5, g, y5), gravcomp::Status::SizeMismatch);
  y = MatX::Constant(3, 12 * 4, 1.0);
  for (BatchPath p : {BatchPath::Portable, BatchPath::Sse2, BatchPath::Avx2, BatchPath::Avx512}) {
    if (!gravcomp::batchPathAvailable(p)) {
      EXPECT_EQ(gravcomp::regressorBatch(chain, batch, q, g, y, p), gravcomp::Status::BadValue);
      EXPECT_TRUE(y.isZero(0.0));
    }
  }
  EXPECT_EQ(gravcomp::regressorBatch(chain, batch, q, g, y), gravcomp::Status::Ok);
}

}  // namespace
