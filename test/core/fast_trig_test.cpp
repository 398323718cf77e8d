// fastSinCos (the sines of the single call and the batch kernels) against libm over the range it
// covers and beyond, one angle at a time and as arrays of any length.
#include <cmath>
#include <limits>
#include <random>
#include <vector>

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

TEST(FastTrig, ArraysOfAnyLengthMatchTheSingleAngleFormIncludingFallbacks) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-50.0, 50.0);
  const double odd[] = {gravcomp::kFastTrigRange * 2, -1e300, NAN, -INFINITY, gravcomp::kFastTrigRange};
  for (int n = 0; n <= 13; ++n) {
    std::vector<double> x(n), s(n, -7), c(n, -7), s_base(n, -7), c_base(n, -7);
    for (int i = 0; i < n; ++i) x[i] = i % 4 == 3 ? odd[(n + i) % 5] : angle(rng);
    gravcomp::fastSinCos(x.data(), n, s.data(), c.data());  // the widest path this CPU has
    gravcomp::detail::sinCosArrayBaseline(x.data(), n, s_base.data(), c_base.data());  // SSE2
    for (int i = 0; i < n; ++i) {
      if (std::isfinite(x[i])) {
        EXPECT_LE(ulpsApart(s_base[i], s[i]), 1.0) << "n " << n << " x " << x[i];
        EXPECT_LE(ulpsApart(c_base[i], c[i]), 1.0) << "n " << n << " x " << x[i];
      }
      double s1, c1;
      gravcomp::fastSinCos(x[i], s1, c1);
      if (std::isnan(x[i]) || std::isinf(x[i])) {
        EXPECT_TRUE(std::isnan(s[i]) && std::isnan(c[i])) << "n " << n << " i " << i;
        continue;
      }
      EXPECT_LE(ulpsApart(s[i], s1), 1.0) << "n " << n << " x " << x[i];
      EXPECT_LE(ulpsApart(c[i], c1), 1.0) << "n " << n << " x " << x[i];
    }
  }
}

TEST(FastTrig, FloatArraysAgreeWithLibmOverTheirRange) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<float> angle(-8000.0f, 8000.0f);
  std::vector<float> x(1001), s(x.size()), c(x.size());
  for (float& a : x) a = angle(rng);
  x[5] = 1e6f;  // beyond float's range: libm
  gravcomp::fastSinCos(x.data(), static_cast<int>(x.size()), s.data(), c.data());
  float worst = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    worst = std::max({worst, std::abs(s[i] - std::sin(x[i])), std::abs(c[i] - std::cos(x[i]))});
  EXPECT_LE(worst, 4 * std::numeric_limits<float>::epsilon());
}

}  // namespace
