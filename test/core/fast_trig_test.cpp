// fastSinCos (the batch kernels' sines, one lane at a time) against libm over the range it covers
// and beyond.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "gravcomp/fast_trig.hpp"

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

}  // namespace
