// fastSinCos against libm over the range it covers and beyond, and the compensation it feeds
// against the same recursion on libm's sines and cosines.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "reference_model.hpp"
#include "torque_compare.hpp"

namespace {

double ulpsApart(double a, double b) { return std::abs(a - b) / std::numeric_limits<double>::epsilon(); }

TEST(FastTrig, AgreesWithLibmWithinAUlpOfOneOverItsRange) {
  std::mt19937_64 rng(7);
  for (double range : {0.8, 3.2, 7.0, 100.0, 1e4, gravcomp::kFastTrigRange}) {
    std::uniform_real_distribution<double> angle(-range, range);
    double worst = 0;
    for (int k = 0; k < 200000; ++k) {
      const double x = angle(rng);
      double s, c;
      gravcomp::fastSinCos(x, s, c);
      worst = std::max({worst, ulpsApart(s, std::sin(x)), ulpsApart(c, std::cos(x))});
    }
    EXPECT_LE(worst, 2.0) << "absolute error in units of 2^-52, |x| <= " << range;
  }
}

TEST(FastTrig, QuadrantEdgesAndSpecialAnglesAreExactEnough) {
  for (int k = -40; k <= 40; ++k) {
    for (double offset : {-1e-12, 0.0, 1e-12}) {
      const double x = k * M_PI / 4 + offset;
      double s, c;
      gravcomp::fastSinCos(x, s, c);
      EXPECT_LE(ulpsApart(s, std::sin(x)), 2.0) << x;
      EXPECT_LE(ulpsApart(c, std::cos(x)), 2.0) << x;
    }
  }
  double s, c;
  gravcomp::fastSinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  gravcomp::fastSinCos(-0.0, s, c);
  EXPECT_EQ(c, 1.0);
}

TEST(FastTrig, FallsBackToLibmBeyondItsRangeAndForNonFiniteAngles) {
  for (double x : {gravcomp::kFastTrigRange * 1.0001, -3e7, 1e300}) {
    double s, c;
    gravcomp::fastSinCos(x, s, c);
    EXPECT_EQ(s, std::sin(x)) << x;
    EXPECT_EQ(c, std::cos(x)) << x;
  }
  double s, c;
  gravcomp::fastSinCos(NAN, s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
  gravcomp::fastSinCos(INFINITY, s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// The compensation on the cached polynomial sines against the thesis's O(N^2) method in long
// double on libm's (independent of the cache): within 1e-12 of max(1, max|tau|), for angles far
// beyond one turn and beyond the fast range.
TEST(FastTrig, CompensationMatchesAnIndependentLongDoubleReference) {
  std::mt19937 rng(11);
  gravcomp_test::RandomChainGenerator random(11);
  for (int trial = 0; trial < 200; ++trial) {
    const gravcomp::ChainSpec spec = random.chain(2 + trial % 12);
    const gravcomp::Chain<double, gravcomp::Dynamic> chain(spec);
    std::uniform_real_distribution<double> wide(-300.0, 300.0);
    Eigen::VectorXd q(chain.size());
    for (int i = 0; i < q.size(); ++i) q[i] = chain.jointType(i) == gravcomp::JointType::Revolute ? wide(rng) : wide(rng) / 3000.0;
    if (trial % 10 == 0) q[0] = chain.jointType(0) == gravcomp::JointType::Revolute ? 2e5 : q[0];  // beyond the fast range: libm
    const Eigen::Vector3d g(0.3, -1.2, -9.7);
    gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
    Eigen::VectorXd tau(chain.size());
    ASSERT_EQ(gravcomp::compensation(chain, ws, q, g, tau), gravcomp::Status::Ok);
    EXPECT_TRUE(gravcomp_test::torquesAgree(tau, gravcomp_test::seedCompensation<long double>(spec, q.cast<long double>(), g.cast<long double>()), 1e-12))
        << "trial " << trial;
  }
}

}  // namespace
