// PayloadEstimator against the core's recursive gravity of the same point mass (Chain::setPayload
// and compensation(), not the regressor the estimator uses): one pose in one gravity gives the
// mass and the centre of mass across gravity, and names the component along it; a second gravity
// gives all; motion, a turning base and bad input give nothing; a tool change drops what came
// before; verify() tells a payload that fits from one that does not; sigma covers the error under
// noise; limits are reported; a tick allocates nothing.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "gravcomp/control/payload_estimator.hpp"
#include "gravcomp/gravcomp.hpp"
#include "gravcomp/raven.hpp"
#include "gravcomp/urdf.hpp"

namespace {
using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::control::PayloadCheck;
using gravcomp::control::PayloadEstimator;
using gravcomp::control::PayloadEstimatorConfig;

const std::string kRaven = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";
const std::string kSixAxis = GRAVCOMP_SOURCE_DIR "/urdf/six_axis_arm.urdf";

// Gravity tilted by `deg` about an axis in the base's xy plane.
Eigen::Vector3d tilted(double deg, const Eigen::Vector3d& axis = Eigen::Vector3d(1, 0.3, 0)) {
  return Eigen::AngleAxisd(deg * M_PI / 180, axis.normalized()) * Eigen::Vector3d(0, 0, -gravcomp::kStandardGravity);
}

// What a payload of `mass` at `com` (from the tool point, last link's axes) needs, by the core's
// recursion on a chain that carries it.
Eigen::VectorXd payloadTorque(const Chain<double, Dynamic>& bare, double mass, const Eigen::Vector3d& com, const Eigen::VectorXd& q,
                              const Eigen::Vector3d& g) {
  Chain<double, Dynamic> loaded = bare;
  const int last = bare.size() - 1;
  const Eigen::Vector3d tool = bare.linkRotation(last).transpose() * bare.toolPointJoint();
  EXPECT_EQ(loaded.setPayload(last, mass, tool + com), gravcomp::Status::Ok);
  return gravcomp::compensation(loaded, q, g) - gravcomp::compensation(bare, q, g);
}

struct Feed {
  PayloadEstimator& estimator;
  double t = 0.0;
  // `seconds` of ticks at 1 kHz, still at q in gravity g, with residual r (plus noise).
  void still(double seconds, const Eigen::VectorXd& q, const Eigen::Vector3d& g, const Eigen::VectorXd& r, double noise = 0.0,
             std::mt19937* rng = nullptr) {
    std::normal_distribution<double> unit(0.0, 1.0);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    Eigen::VectorXd residual = r;
    for (int k = 0; k < static_cast<int>(seconds * 1000); ++k, t += 1e-3) {
      for (Eigen::Index j = 0; j < r.size(); ++j) residual[j] = r[j] + (rng ? noise * unit(*rng) : 0.0);
      estimator.add(t, q, zero, NAN, g, residual);
    }
  }
  void moving(double seconds, const Eigen::VectorXd& q) {
    const Eigen::VectorXd fast = Eigen::VectorXd::Constant(q.size(), 0.5);
    for (int k = 0; k < static_cast<int>(seconds * 1000); ++k, t += 1e-3)
      estimator.add(t, q, fast, NAN, tilted(0), Eigen::VectorXd::Constant(q.size(), 1.0));
  }
};

TEST(PayloadEstimator, OnePoseInOneGravityGivesTheMassAndTheCentreOfMassAcrossGravity) {
  const Chain<double, Dynamic> raven(gravcomp::specFromUrdfFile(kRaven));
  PayloadEstimator estimator(raven, PayloadEstimatorConfig{});
  const Eigen::VectorXd q = gravcomp::raven::home();
  const Eigen::Vector3d g = tilted(20), com(0.01, -0.02, 0.03);
  Feed feed{estimator};
  EXPECT_EQ(estimator.estimate().stretches, 0);
  feed.still(0.4, q, g, payloadTorque(raven, 0.25, com, q, g));
  EXPECT_EQ(estimator.estimate().stretches, 0) << "nothing before the settling time";
  feed.still(0.6, q, g, payloadTorque(raven, 0.25, com, q, g));
  const auto e = estimator.estimate();
  EXPECT_EQ(e.stretches, 1);
  ASSERT_TRUE(e.determined[0]);
  EXPECT_NEAR(e.mass, 0.25, 1e-9);
  // The centre of mass along gravity (in the last link's axes) is not seen and stays at the prior (0).
  ASSERT_EQ(e.unseen_com_directions, 1);
  const Eigen::Vector3d d = e.unseen_com;
  EXPECT_NEAR(d.dot(e.com), 0.0, 1e-9);
  // Across it, exact.
  EXPECT_LT(((com - d * d.dot(com)) - (e.com - d * d.dot(e.com))).norm(), 1e-9);
  // That direction is gravity's, seen from the last link: moving the mass along it changes no torque.
  const Eigen::VectorXd moved = payloadTorque(raven, 0.25, com + 0.05 * d, q, g);
  EXPECT_LT((moved - payloadTorque(raven, 0.25, com, q, g)).norm(), 1e-9);
}

TEST(PayloadEstimator, TwoGravitiesAtTwoPosesDetermineEverything) {
  const Chain<double, Dynamic> arm(gravcomp::specFromUrdfFile(kSixAxis));
  PayloadEstimator estimator(arm, PayloadEstimatorConfig{});
  const Eigen::Vector3d com(0.02, 0.01, 0.05);
  Eigen::VectorXd q1(6), q2(6);
  q1 << 0.1, -0.8, 1.2, -0.3, 0.6, 0.2;
  q2 << 0.4, -0.5, 0.9, 0.5, -0.7, 1.0;
  Feed feed{estimator};
  feed.still(1.0, q1, tilted(0), payloadTorque(arm, 2.0, com, q1, tilted(0)));
  feed.moving(0.5, q1);
  feed.still(1.0, q2, tilted(15), payloadTorque(arm, 2.0, com, q2, tilted(15)));
  const auto e = estimator.estimate();
  EXPECT_EQ(e.stretches, 2);
  for (bool d : e.determined) EXPECT_TRUE(d);
  EXPECT_EQ(e.unseen_com_directions, 0);
  EXPECT_NEAR(e.mass, 2.0, 1e-9);
  EXPECT_LT((e.com - com).norm(), 1e-9);
  EXPECT_TRUE(e.within_limits);
}

TEST(PayloadEstimator, MotionATurningBaseAndBadInputAreNotQuiet) {
  const Chain<double, Dynamic> raven(gravcomp::specFromUrdfFile(kRaven));
  PayloadEstimator estimator(raven, PayloadEstimatorConfig{});
  const Eigen::VectorXd q = gravcomp::raven::home(), r = Eigen::Vector3d(0.3, 0.1, 2.0);
  Feed feed{estimator};
  feed.moving(2.0, q);
  EXPECT_EQ(estimator.estimate().stretches, 0);
  for (int k = 0; k < 2000; ++k, feed.t += 1e-3) estimator.add(feed.t, q, Eigen::Vector3d::Zero(), 0.05, tilted(0), r);  // the base turns
  EXPECT_EQ(estimator.estimate().stretches, 0);
  const Eigen::Vector3d nan_residual(NAN, 0, 0);
  for (int k = 0; k < 2000; ++k, feed.t += 1e-3) estimator.add(feed.t, q, Eigen::Vector3d::Zero(), NAN, tilted(0), nan_residual);
  for (int k = 0; k < 2000; ++k, feed.t += 1e-3) estimator.add(feed.t, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), NAN, tilted(0), r);
  EXPECT_EQ(estimator.estimate().stretches, 0);
  EXPECT_EQ(estimator.estimate().mass, 0.0);
  EXPECT_EQ(estimator.verify(), PayloadCheck::NoStretch);
}

TEST(PayloadEstimator, AToolChangeDropsWhatCameBeforeAndVerifyTellsFitFromMisfit) {
  const Chain<double, Dynamic> raven(gravcomp::specFromUrdfFile(kRaven));
  PayloadEstimator estimator(raven, PayloadEstimatorConfig{});
  const Eigen::VectorXd q = gravcomp::raven::home();
  const Eigen::Vector3d g = tilted(20), com(0, 0, 0.02);
  Feed feed{estimator};
  feed.still(2.0, q, g, Eigen::VectorXd::Zero(3));  // no tool
  EXPECT_NEAR(estimator.estimate().mass, 0.0, 1e-12);
  EXPECT_EQ(estimator.verify(), PayloadCheck::Agrees);
  feed.moving(0.2, q);  // the tool goes on
  feed.still(1.0, q, g, payloadTorque(raven, 0.25, com, q, g));
  EXPECT_NEAR(estimator.estimate().mass, 0.25, 1e-9) << "the stretch without the tool no longer counts";
  EXPECT_EQ(estimator.verify(), PayloadCheck::Contradicts);  // the payload in use is still none
  estimator.set(0.25, com);
  feed.still(1.0, q, g, payloadTorque(raven, 0.25, com, q, g));
  EXPECT_EQ(estimator.verify(), PayloadCheck::Agrees);
  estimator.set(0.30, com);
  feed.still(1.0, q, g, payloadTorque(raven, 0.25, com, q, g));
  EXPECT_EQ(estimator.verify(), PayloadCheck::Contradicts);
  estimator.reset();
  EXPECT_EQ(estimator.estimate().stretches, 0);
}

TEST(PayloadEstimator, SigmaCoversTheErrorUnderNoiseAndLimitsAreReported) {
  const Chain<double, Dynamic> arm(gravcomp::specFromUrdfFile(kSixAxis));
  PayloadEstimatorConfig config;
  config.torque_floor = 0.02;
  PayloadEstimator estimator(arm, config);
  Eigen::VectorXd q1(6), q2(6);
  q1 << 0.1, -0.8, 1.2, -0.3, 0.6, 0.2;
  q2 << 0.4, -0.5, 0.9, 0.5, -0.7, 1.0;
  const Eigen::Vector3d com(0.02, 0.01, 0.05);
  std::mt19937 rng(5);
  Feed feed{estimator};
  // A floor of 0.02 N m per stretch: each stretch's mean off by that much, as a model error would.
  Eigen::VectorXd bias1(6), bias2(6);
  bias1 << 0.02, -0.02, 0.01, 0.02, -0.01, 0.0;
  bias2 << -0.01, 0.02, -0.02, 0.0, 0.02, -0.02;
  feed.still(1.0, q1, tilted(0), payloadTorque(arm, 2.0, com, q1, tilted(0)) + bias1, 0.05, &rng);
  feed.moving(0.5, q1);
  feed.still(1.0, q2, tilted(15), payloadTorque(arm, 2.0, com, q2, tilted(15)) + bias2, 0.05, &rng);
  const auto e = estimator.estimate();
  EXPECT_GT(e.sigma[0], 0.0);
  EXPECT_LT(std::abs(e.mass - 2.0), 4 * e.sigma[0]);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(e.com[i] - com[i]), 4 * e.sigma[1 + i]) << i;
  EXPECT_LT(e.sigma[0], 0.05);
  // Far more than payload_max: reported, for the controller to refuse.
  PayloadEstimator heavy(arm, config);
  Feed feed2{heavy};
  feed2.still(1.0, q1, tilted(10), payloadTorque(arm, 12.0, com, q1, tilted(10)));
  EXPECT_NEAR(heavy.estimate().mass, 12.0, 1e-6);
  EXPECT_FALSE(heavy.estimate().within_limits);
}

TEST(PayloadEstimator, ATickAndAnEstimateAllocateNothing) {
  GRAVCOMP_ASSERT_COUNTS_ALLOCATIONS();
  const Chain<double, Dynamic> arm(gravcomp::specFromUrdfFile(kSixAxis));
  PayloadEstimator estimator(arm, PayloadEstimatorConfig{});
  Eigen::VectorXd q(6), qdot = Eigen::VectorXd::Zero(6), r = Eigen::VectorXd::Constant(6, 0.5);
  q << 0.1, -0.8, 1.2, -0.3, 0.6, 0.2;
  const Eigen::Vector3d g = tilted(10);
  double mass = 0.0;
  gravcomp::testing::AllocationWatch watch;
  for (int k = 0; k < 3000; ++k) {
    if (k == 2000) qdot.setConstant(1.0);  // a stretch ends
    estimator.add(1e-3 * k, q, qdot, NAN, g, r);
    mass += estimator.estimate().mass;
    (void)estimator.verify();
  }
  const auto counts = watch.stop();
  EXPECT_EQ(counts.total(), 0);
  EXPECT_TRUE(std::isfinite(mass));
}

TEST(PayloadEstimator, BadSettingsAreRefused) {
  const Chain<double, Dynamic> raven(gravcomp::specFromUrdfFile(kRaven));
  for (double PayloadEstimatorConfig::*field : {&PayloadEstimatorConfig::quiet_speed, &PayloadEstimatorConfig::payload_max,
                                                 &PayloadEstimatorConfig::payload_radius, &PayloadEstimatorConfig::torque_floor}) {
    PayloadEstimatorConfig c;
    c.*field = 0.0;
    EXPECT_THROW(PayloadEstimator(raven, c), gravcomp::control::ConfigError);
    c.*field = NAN;
    EXPECT_THROW(PayloadEstimator(raven, c), gravcomp::control::ConfigError);
  }
}

}  // namespace
