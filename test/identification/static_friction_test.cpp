// Static friction from paired holds, against holds made in closed form: at each pose the torque
// from below is g + f and from above g - f (g differs from pose to pose), so half the
// difference is f whatever the masses; the pairs' scatter is their standard deviation.

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gravcomp/identification/holds_csv.hpp"
#include "gravcomp/identification/static_friction.hpp"

namespace {
using gravcomp::identification::estimateStaticFriction;
using gravcomp::identification::HoldsError;
using gravcomp::identification::readHoldsTableText;

const std::string kHeader = "q_b,q_a,tau_b,tau_a,f_x,f_y,f_z,pair,side";

// A row at pose `pair` approached from `side` with friction (fa, fb) on joints a and b.
std::string row(int pair, int side, double fa, double fb) {
  const double ga = 1.5 * std::sin(pair + 1.0), gb = -0.7 * std::cos(pair + 2.0);
  char line[256];
  std::snprintf(line, sizeof line, "%g,%g,%.17g,%.17g,0,0,9.81,%d,%d\n", 0.1 * pair, 0.2 * pair, gb - side * fb, ga - side * fa, pair, side);
  return line;
}

TEST(StaticFriction, HalfThePairsDifferenceIsTheFriction) {
  std::string text = kHeader + "\n";
  const double jitter[4] = {0.01, -0.02, 0.015, -0.005};
  for (int p = 0; p < 4; ++p) text += row(p, -1, 0.4 + jitter[p], 2.0) + row(p, 1, 0.4 + jitter[p], 2.0);
  text += row(7, -1, 9.0, 9.0);       // a pair with one side only: left out
  text += "0,0,5,5,0,0,9.81,-1,0\n";  // a hold of no pair
  const auto f = estimateStaticFriction({readHoldsTableText(text, "holds.csv")}, {"a", "b"});
  EXPECT_EQ(f.pairs, 4);
  EXPECT_NEAR(f.friction[0], 0.4 + (0.01 - 0.02 + 0.015 - 0.005) / 4, 1e-12);
  EXPECT_NEAR(f.friction[1], 2.0, 1e-12);
  const double mean = (0.01 - 0.02 + 0.015 - 0.005) / 4;
  double sum = 0;
  for (double j : jitter) sum += (j - mean) * (j - mean);
  EXPECT_NEAR(f.sigma[0], std::sqrt(sum / 3), 1e-12);
  EXPECT_NEAR(f.sigma[1], 0.0, 1e-12);
}

TEST(StaticFriction, ResidualsAgainstAModelReplaceTheTorques) {
  // Two pairs; the residuals (each hold's torque less a model's) carry friction 0.2 on a and 0.6
  // on b, whatever the torques say.
  std::string text = kHeader + "\n" + row(0, -1, 5, 5) + row(0, 1, 5, 5) + row(1, -1, 5, 5) + row(1, 1, 5, 5);
  const auto table = readHoldsTableText(text, "holds.csv");
  Eigen::MatrixXd residuals(4, 2);
  residuals << 0.2, 0.6, -0.2, -0.6, 0.25, 0.7, -0.15, -0.5;
  const auto f = estimateStaticFriction({table}, {"a", "b"}, residuals);
  EXPECT_EQ(f.pairs, 2);
  EXPECT_NEAR(f.friction[0], 0.2, 1e-12);
  EXPECT_NEAR(f.friction[1], 0.6, 1e-12);
  EXPECT_THROW(estimateStaticFriction({table}, {"a", "b"}, Eigen::MatrixXd::Zero(3, 2)), HoldsError);
  EXPECT_THROW(estimateStaticFriction({table}, {"a", "b"}, Eigen::MatrixXd::Zero(4, 3)), HoldsError);
}

TEST(StaticFriction, WithoutPairsItSaysWhatItNeeds) {
  const std::string unpaired = "q_a,tau_a,f_x,f_y,f_z\n0,1,0,0,9.81\n";
  EXPECT_THROW(estimateStaticFriction({readHoldsTableText(unpaired, "old.csv")}, {"a"}), HoldsError);
  const std::string one_sided = "q_a,tau_a,f_x,f_y,f_z,pair,side\n0,1,0,0,9.81,0,-1\n0,1,0,0,9.81,1,1\n";
  EXPECT_THROW(estimateStaticFriction({readHoldsTableText(one_sided, "one.csv")}, {"a"}), HoldsError);
  EXPECT_THROW(estimateStaticFriction({readHoldsTableText(one_sided, "one.csv")}, {"z"}), HoldsError);
  EXPECT_THROW(readHoldsTableText("q_a,tau_a,f_x,f_y,f_z,pair,side\n0,1,0,0,9.81,0,2\n", "bad.csv"), HoldsError);
  EXPECT_THROW(readHoldsTableText("q_a,tau_a,f_x,f_y,f_z,pair,side\n0,1,0,0,9.81,0.5,1\n", "bad.csv"), HoldsError);
}

}  // namespace
