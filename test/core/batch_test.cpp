// compensationBatch against the single call, configuration by configuration, on every path this
// CPU has, in double and float, with tails, bad columns and bad sizes.
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/batch.hpp"
#include "gravcomp/gravcomp.hpp"
#include "batch_paths.hpp"
#include "random_chain.hpp"

namespace {

using gravcomp::BatchPath;
using MatX = Eigen::MatrixXd;

std::vector<BatchPath> pathsHere() { return gravcomp_test::batchPathsHere(); }

// Random configurations (angles up to several turns, some beyond the polynomial's range) and
// apparent gravities.
void randomInputs(const gravcomp::Chain<double, gravcomp::Dynamic>& chain, long count, std::mt19937_64& rng, MatX& q, Eigen::Matrix3Xd& g) {
  std::uniform_real_distribution<double> angle(-20.0, 20.0), unit(-1.0, 1.0);
  q.resize(chain.size(), count);
  g.resize(3, count);
  for (long k = 0; k < count; ++k) {
    for (int i = 0; i < chain.size(); ++i)
      q(i, k) = chain.jointType(i) == gravcomp::JointType::Revolute ? (k % 13 == 5 ? 3e5 * unit(rng) : angle(rng)) : 0.3 * unit(rng);
    g.col(k) = Eigen::Vector3d(unit(rng), unit(rng), -9.81 + unit(rng)) * (1 + unit(rng));
  }
}

TEST(Batch, EveryPathAgreesWithTheSingleCallOnEveryConfiguration) {
  ASSERT_FALSE(pathsHere().empty());
  std::mt19937_64 rng(3);
  gravcomp_test::RandomChainGenerator random(21);
  for (int trial = 0; trial < 60; ++trial) {
    const gravcomp::Chain<double, gravcomp::Dynamic> chain(random.chain(1 + trial % 14));
    const long count = std::vector<long>{1, 2, 3, 5, 8, 9, 16, 17, 33, 100}[static_cast<std::size_t>(trial % 10)];
    MatX q;
    Eigen::Matrix3Xd g;
    randomInputs(chain, count, rng, q, g);
    MatX expected(chain.size(), count);
    gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
    for (long k = 0; k < count; ++k) {
      Eigen::VectorXd tau(chain.size());
      ASSERT_EQ(gravcomp::compensation(chain, ws, q.col(k), Eigen::Vector3d(g.col(k)), tau), gravcomp::Status::Ok);
      expected.col(k) = tau;
    }
    gravcomp::BatchWorkspace<double> batch(chain);
    for (BatchPath path : pathsHere()) {
      MatX tau = MatX::Constant(chain.size(), count, 7.0);
      ASSERT_EQ(gravcomp::compensationBatch(chain, batch, q, g, tau, path), gravcomp::Status::Ok) << gravcomp::batchPathName(path);
      for (long k = 0; k < count; ++k) {
        const double scale = std::max(1.0, expected.col(k).cwiseAbs().maxCoeff());
        EXPECT_LT((tau.col(k) - expected.col(k)).cwiseAbs().maxCoeff() / scale, 1e-12)
            << gravcomp::batchPathName(path) << " trial " << trial << " configuration " << k;
      }
    }
  }
}

TEST(Batch, FloatBatchesAgreeWithTheDoubleSingleCallToFloatPrecision) {
  std::mt19937_64 rng(4);
  gravcomp_test::RandomChainGenerator random(22);
  for (int trial = 0; trial < 30; ++trial) {
    const gravcomp::ChainSpec spec = random.chain(1 + trial % 8);
    const gravcomp::Chain<double, gravcomp::Dynamic> chain(spec);
    const gravcomp::Chain<float, gravcomp::Dynamic> chain_f(spec);
    const long count = 1 + trial * 3;
    MatX q;
    Eigen::Matrix3Xd g;
    randomInputs(chain, count, rng, q, g);
    for (long k = 0; k < count; ++k)  // float's polynomial covers 8000 rad
      for (int i = 0; i < chain.size(); ++i) q(i, k) = std::fmod(q(i, k), 1000.0);
    gravcomp::BatchWorkspace<float> batch(chain_f);
    const Eigen::MatrixXf qf = q.cast<float>();
    const Eigen::Matrix3Xf gf = g.cast<float>();
    gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
    for (BatchPath path : pathsHere()) {
      Eigen::MatrixXf tau(chain.size(), count);
      ASSERT_EQ(gravcomp::compensationBatch(chain_f, batch, qf, gf, tau, path), gravcomp::Status::Ok);
      for (long k = 0; k < count; ++k) {
        Eigen::VectorXd expected(chain.size());
        ASSERT_EQ(gravcomp::compensation(chain, ws, Eigen::VectorXd(qf.col(k).cast<double>()), Eigen::Vector3d(gf.col(k).cast<double>()), expected),
                  gravcomp::Status::Ok);
        const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
        EXPECT_LT((tau.col(k).cast<double>() - expected).cwiseAbs().maxCoeff() / scale, 2e-4) << gravcomp::batchPathName(path) << " " << trial;
      }
    }
  }
}

TEST(Batch, ABadColumnIsZeroedAndTheRestComputed) {
  gravcomp_test::RandomChainGenerator random(23);
  const gravcomp::Chain<double, gravcomp::Dynamic> chain(random.chain(5));
  std::mt19937_64 rng(5);
  MatX q;
  Eigen::Matrix3Xd g;
  randomInputs(chain, 9, rng, q, g);
  q(2, 3) = NAN;
  g(1, 6) = INFINITY;
  gravcomp::BatchWorkspace<double> batch(chain);
  MatX tau(chain.size(), 9);
  EXPECT_EQ(gravcomp::compensationBatch(chain, batch, q, g, tau), gravcomp::Status::NonFiniteInput);
  EXPECT_TRUE(tau.col(3).isZero(0.0));
  EXPECT_TRUE(tau.col(6).isZero(0.0));
  gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
  Eigen::VectorXd single(chain.size());
  ASSERT_EQ(gravcomp::compensation(chain, ws, q.col(4), Eigen::Vector3d(g.col(4)), single), gravcomp::Status::Ok);
  EXPECT_LT((tau.col(4) - single).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Batch, WrongSizesAndUnavailablePathsComputeNothing) {
  gravcomp_test::RandomChainGenerator random(24);
  const gravcomp::Chain<double, gravcomp::Dynamic> chain(random.chain(4));
  gravcomp::BatchWorkspace<double> batch(chain);
  MatX q = MatX::Zero(4, 5), tau = MatX::Constant(4, 5, 1.0);
  Eigen::Matrix3Xd g = Eigen::Matrix3Xd::Zero(3, 4);
  EXPECT_EQ(gravcomp::compensationBatch(chain, batch, q, g, tau), gravcomp::Status::SizeMismatch);
  EXPECT_TRUE(tau.isZero(0.0));
  const gravcomp::Chain<double, gravcomp::Dynamic> other(random.chain(3));
  g = Eigen::Matrix3Xd::Zero(3, 5);
  MatX q3 = MatX::Zero(3, 5), tau3(3, 5);
  EXPECT_EQ(gravcomp::compensationBatch(other, batch, q3, g, tau3), gravcomp::Status::SizeMismatch);
  for (BatchPath p : {BatchPath::Portable, BatchPath::Sse2, BatchPath::Avx2, BatchPath::Avx512}) {
    if (!gravcomp::batchPathAvailable(p)) {
      EXPECT_EQ(gravcomp::compensationBatch(chain, batch, q, g, tau, p), gravcomp::Status::BadValue);
    }
  }
  EXPECT_TRUE(gravcomp::batchPathAvailable(gravcomp::bestBatchPath()));
  EXPECT_EQ(gravcomp::compensationBatch(chain, batch, q, g, tau), gravcomp::Status::Ok);
}

}  // namespace
