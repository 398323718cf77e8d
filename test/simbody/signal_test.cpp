// Signal: values against hand integration, derivatives against finite differences.
#include <cmath>

#include <gtest/gtest.h>

#include "gravcomp/simbody/signal.hpp"

namespace {
using gravcomp::simbody::Signal;

void expectDerivativesConsistent(const Signal& s, double t) {
  const double h = 1e-5;
  EXPECT_NEAR(s.rate(t), (s.value(t + h) - s.value(t - h)) / (2 * h), 1e-6) << "t = " << t;
  EXPECT_NEAR(s.acceleration(t), (s.rate(t + h) - s.rate(t - h)) / (2 * h), 1e-6) << "t = " << t;
}

TEST(Signal, ZeroByDefault) {
  const Signal s;
  EXPECT_TRUE(s.isZero());
  EXPECT_TRUE(s.isConstant());
  EXPECT_EQ(s.value(3.0), 0.0);
}

TEST(Signal, SinusoidHasExactDerivatives) {
  const Signal s = Signal::sinusoid(0.3, 1.7, 0.4);
  const double w = 2 * M_PI * 1.7;
  EXPECT_NEAR(s.value(0.2), 0.3 * std::sin(w * 0.2 + 0.4), 1e-15);
  EXPECT_NEAR(s.acceleration(0.2), -w * w * s.value(0.2), 1e-12);
  for (double t : {0.0, 0.13, 1.9}) expectDerivativesConsistent(s, t);
  EXPECT_FALSE(s.isConstant());
}

TEST(Signal, AccelerationSegmentsIntegrateByHand) {
  // +1 m/s^2 for 2 s, coast 1 s, -2 m/s^2 for 1 s, then coast at the final rate.
  const Signal s = Signal::accelerationSegments({{2.0, 1.0}, {1.0, 0.0}, {1.0, -2.0}});
  EXPECT_NEAR(s.value(1.0), 0.5, 1e-15);
  EXPECT_NEAR(s.value(2.5), 2.0 + 2.0 * 0.5, 1e-15);
  EXPECT_NEAR(s.value(3.5), 4.0 + 2.0 * 0.5 - 0.25, 1e-15);
  EXPECT_NEAR(s.rate(3.5), 1.0, 1e-15);
  EXPECT_NEAR(s.acceleration(3.5), -2.0, 0.0);
  EXPECT_NEAR(s.value(6.0), 5.0 + 0.0 * 2.0, 1e-15);  // rate 0 after the last segment
  EXPECT_EQ(s.acceleration(-1.0), 0.0);
  EXPECT_EQ(s.acceleration(0.0), 1.0);  // the first segment holds from t = 0 on
  for (double t : {0.7, 2.4, 3.3, 5.0}) expectDerivativesConsistent(s, t);
}

TEST(Signal, SumsAddTermByTerm) {
  const Signal a = Signal::linear(0.5, 1.0), b = Signal::sinusoid(2.0, 0.5);
  const Signal sum = a + b;
  for (double t : {0.0, 0.3, 2.2}) {
    EXPECT_DOUBLE_EQ(sum.value(t), a.value(t) + b.value(t));
    EXPECT_DOUBLE_EQ(sum.rate(t), a.rate(t) + b.rate(t));
    expectDerivativesConsistent(sum, t);
  }
  EXPECT_FALSE(a.isConstant());
  EXPECT_TRUE(Signal::constant(0.3).isConstant());
}
}  // namespace
