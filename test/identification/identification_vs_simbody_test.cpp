// MassIdentifier against holds it shares no code with: the torques come from Simbody's inverse
// dynamics (the harness's holdTorque) on bases tilted and held still, the readings from its ideal
// accelerometer, for the RAVEN and seeded random URDF chains. The nominal model differs from the
// URDF Simbody builds (masses and centres of mass perturbed); held-out Simbody holds on other
// tilts must be predicted to rounding.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"
#include "gravcomp/simbody/harness.hpp"
#include "gravcomp/urdf.hpp"
#include "random_urdf.hpp"
#include "truth_models.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::identification::Hold;

// A base tilted by `degrees` about the horizontal axis at `heading` (rad), still.
std::string tiltSpec(double heading, double degrees) {
  char text[160];
  std::snprintf(text, sizeof text, "tilt axis=[%.17g,%.17g,0] deg=%.17g", std::cos(heading), std::sin(heading), degrees);
  return text;
}

// `per_tilt` holds at random poses on each of `tilts` still bases, from Simbody.
std::vector<Hold> simbodyHolds(const gravcomp::simbody::UrdfDocument& urdf, const Chain<double, Dynamic>& chain,
                               gravcomp_test::RandomChainGenerator& random, int tilts, int per_tilt) {
  std::vector<Hold> holds;
  for (int t = 0; t < tilts; ++t) {
    const std::string spec = tiltSpec(random.uniform(0.0, 2.0 * M_PI), random.uniform(3.0, 25.0));
    gravcomp::simbody::SimbodyArm arm(urdf, gravcomp::simbody::parseMotion(spec));
    EXPECT_EQ(arm.jointNames(), chain.jointNames());
    const Eigen::Vector3d reading = arm.sensor(1.0, gravcomp::simbody::SensorMount{}).specific_force;
    for (int k = 0; k < per_tilt; ++k) {
      Hold hold;
      hold.q.resize(chain.size());
      for (int i = 0; i < chain.size(); ++i)
        hold.q[i] = gravcomp_test::drawWithin(random, chain.lowerLimits()[i], chain.upperLimits()[i],
                                              chain.jointType(i) == gravcomp::JointType::Revolute ? 2.5 : 0.3);
      hold.tau = arm.holdTorque(1.0, hold.q);
      hold.specific_force = reading;
      holds.push_back(hold);
    }
  }
  return holds;
}

// Identifies `training` on a perturbed nominal model and predicts `held_out`; returns the rank.
int checkAgainstSimbody(const std::string& xml, std::uint64_t seed) {
  gravcomp_test::RandomChainGenerator random(seed);
  const gravcomp::simbody::UrdfDocument urdf{xml, "seed " + std::to_string(seed)};
  const gravcomp::ChainSpec truth_spec = gravcomp::specFromUrdfString(xml);
  Chain<double, Dynamic> nominal(gravcomp_test::perturbedSpec(truth_spec, random));
  const Chain<double, Dynamic> geometry(truth_spec);
  const std::vector<Hold> training = simbodyHolds(urdf, geometry, random, 8, 6 * geometry.size());
  const std::vector<Hold> held_out = simbodyHolds(urdf, geometry, random, 3, 10);
  std::vector<std::size_t> all(training.size());
  for (std::size_t k = 0; k < all.size(); ++k) all[k] = k;
  const gravcomp::identification::Result result = gravcomp::identification::identifyHolds(
      nominal, training, all, {}, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  EXPECT_TRUE(result.fixes.empty());
  EXPECT_EQ(result.rank, gravcomp_test::stackedRank(nominal, training));
  EXPECT_GT(result.residual_rms_nominal, 1e3 * result.residual_rms);  // the perturbed nominal is far off
  gravcomp::identification::HoldPredictor predicted(nominal, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const double scale = gravcomp_test::largestTorque(training);
  for (const Hold& hold : held_out) {
    const Eigen::VectorXd error = predicted(result.theta, hold) - hold.tau;
    EXPECT_TRUE(error.allFinite());
    EXPECT_LT(error.cwiseAbs().maxCoeff(), 1e-8 * scale) << "q " << hold.q.transpose();
  }
  return result.rank;
}

std::string fileText(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(IdentificationVsSimbody, RavenOnTiltedStillBases) {
  // Its first axis is horizontal and every tilt about it is a shift of q1: rank 5 of 12
  // (docs/design.md §8), with or without tilts.
  EXPECT_EQ(checkAgainstSimbody(fileText(GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf"), 1), 5);
}

TEST(IdentificationVsSimbody, RandomUrdfChainsOnTiltedStillBases) {
  for (unsigned seed = 2; seed <= 4; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    gravcomp::testing::RandomUrdfGenerator generator(seed);
    const int rank = checkAgainstSimbody(generator.make(2 + static_cast<int>(seed)).xml, seed);
    EXPECT_GT(rank, 0);
  }
}

}  // namespace
