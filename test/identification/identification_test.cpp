// MassIdentifier and estimateMounting against truth models they were not told: exact recovery of
// the identifiable combinations from noise-free holds, the goals under torque noise, level-only
// data reported rank-deficient, masses held physical, offsets, and the sensor's mounting and bias.

#include <cmath>
#include <iostream>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/identification.hpp"
#include "torque_compare.hpp"
#include "truth_models.hpp"

namespace {

using gravcomp::Chain;
using gravcomp::Dynamic;
using gravcomp::Status;
using gravcomp::identification::Hold;
using gravcomp::identification::MassIdentifier;
using gravcomp::identification::Result;
using gravcomp::identification::Settings;
using gravcomp_test::RandomChainGenerator;

constexpr double kDeg = M_PI / 180.0;

Result identify(const Chain<double, Dynamic>& nominal, const std::vector<Hold>& holds, const Settings& settings = {},
                const Eigen::Matrix3d& mounting = Eigen::Matrix3d::Identity(), const Eigen::Vector3d& bias = Eigen::Vector3d::Zero()) {
  MassIdentifier<Dynamic> identifier(nominal, settings);
  for (const Hold& h : holds)
    EXPECT_EQ(identifier.addHold(h.q, gravcomp::identification::apparentGravity(mounting, bias, h.specific_force), h.tau), Status::Ok);
  return identifier.solve();
}

// The largest prediction error on `holds`, per joint RMS error. A prediction that is not finite
// (predict() gives NaN when the regressor fails) is a failure here and makes `worst` infinite.
struct Prediction {
  double worst = 0.0;
  Eigen::VectorXd rms;
};
Prediction predictionError(const Chain<double, Dynamic>& nominal, const Result& result, const std::vector<Hold>& holds,
                           const std::vector<Eigen::VectorXd>& truth) {
  Prediction p;
  p.rms = Eigen::VectorXd::Zero(nominal.size());
  for (std::size_t k = 0; k < holds.size(); ++k) {
    const Eigen::Vector3d g = -holds[k].specific_force;
    const Eigen::VectorXd e = gravcomp_test::predict(nominal, result.theta, holds[k].q, g) - truth[k];
    EXPECT_TRUE(e.allFinite()) << "hold " << k;
    p.worst = e.allFinite() ? std::max(p.worst, e.cwiseAbs().maxCoeff()) : INFINITY;
    p.rms += e.cwiseAbs2();
  }
  p.rms = (p.rms / static_cast<double>(holds.size())).cwiseSqrt();
  return p;
}

std::vector<Eigen::VectorXd> torques(const std::vector<Hold>& holds) {
  std::vector<Eigen::VectorXd> out;
  for (const Hold& h : holds) out.push_back(h.tau);
  return out;
}

TEST(Identification, NoiseFreeHoldsPredictHeldOutHoldsExactly) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const int n = 3 + static_cast<int>(seed % 5);  // 3..7 joints
    const gravcomp::ChainSpec nominal_spec = random.chain(n);
    const Chain<double, Dynamic> nominal(nominal_spec);
    Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(nominal_spec, random));
    ASSERT_EQ(truth.setPayload(n - 1, 0.05, Eigen::Vector3d(0.01, -0.02, 0.03)), Status::Ok);
    const auto training = gravcomp_test::makeHolds(truth, random, 40 * n, 25 * kDeg);
    const auto held_out = gravcomp_test::makeHolds(truth, random, 50, 25 * kDeg);
    const Result result = identify(nominal, training);
    const Prediction p = predictionError(nominal, result, held_out, torques(held_out));
    EXPECT_LE(p.worst, 1e-6 * gravcomp_test::largestTorque(training));
    EXPECT_EQ(result.holds, 40 * n);
    EXPECT_GT(result.tilted_holds, 30 * n);
    EXPECT_EQ(result.rank, gravcomp_test::stackedRank(nominal, training));
    EXPECT_LT(result.rank, result.parameter_count);  // the first link's mass, at least
    // The first link's mass sits on joint 1's axis: it never loads a joint, so it stays nominal.
    EXPECT_EQ(result.parameters[0].name, nominal.linkNames()[0] + ".m");
    if (nominal.jointType(0) == gravcomp::JointType::Revolute) {
      EXPECT_NEAR(result.parameters[0].determined, 0.0, 1e-9);
      EXPECT_DOUBLE_EQ(result.theta[0], nominal.linkMass(0));
    }
    // From the factor's residual, computed to rounding of the torques.
    EXPECT_LT(result.residual_rms, 1e-6 * gravcomp_test::largestTorque(training));
    EXPECT_GT(result.residual_rms_nominal, 100 * result.residual_rms);
    for (const auto& fix : result.fixes) EXPECT_FALSE(fix.changes_fit) << "link " << fix.link;
    for (int j = 0; j < n; ++j) EXPECT_GE(result.theta[4 * j], 0.0);
  }
}

TEST(Identification, TorqueNoiseMeetsTheGoalPerJoint) {
  for (std::uint64_t seed = 11; seed <= 14; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const int n = seed == 11 ? 7 : 3 + static_cast<int>(seed % 4);
    const gravcomp::ChainSpec nominal_spec = random.chain(n);
    const Chain<double, Dynamic> nominal(nominal_spec);
    const Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(nominal_spec, random));
    const auto clean = gravcomp_test::makeHolds(truth, random, 60 * n, 25 * kDeg);
    const double sigma = 0.005 * gravcomp_test::largestTorque(clean);
    std::vector<Hold> noisy = clean;
    for (Hold& h : noisy)
      for (int i = 0; i < n; ++i) h.tau[i] += sigma * random.normal();
    const Result result = identify(nominal, noisy);
    const auto held_out = gravcomp_test::makeHolds(truth, random, 200, 25 * kDeg);
    const Prediction p = predictionError(nominal, result, held_out, torques(held_out));
    for (int i = 0; i < n; ++i) {
      double largest = 0.0;  // of the holds as measured
      for (const Hold& h : noisy) largest = std::max(largest, std::abs(h.tau[i]));
      EXPECT_LE(p.rms[i], 0.015 * largest) << "joint " << i;
    }
    EXPECT_NEAR(result.sigma_residual, sigma, 0.2 * sigma);
  }
}

// A shoulder-elbow arm whose first axis is vertical in B, as most industrial arms: on a level base
// nothing loads joint 1.
gravcomp::ChainSpec verticalFirstAxisArm() {
  gravcomp::ChainSpec spec;
  const char* names[] = {"turret", "upper_arm", "forearm"};
  const Eigen::Vector3d positions[] = {{0, 0, 0}, {0, 0.12, 0.09}, {0.42, 0, 0}};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY()};
  const double masses[] = {3.7, 8.4, 2.3};
  const Eigen::Vector3d coms[] = {{0.01, 0.02, 0.05}, {0.21, 0.0, 0.03}, {0.18, 0.01, 0.0}};
  for (int j = 0; j < 3; ++j) {
    gravcomp::JointSpec joint;
    joint.name = std::string(names[j]) + "_joint";
    joint.link_name = names[j];
    joint.position = positions[j];
    joint.axis = axes[j];
    joint.link.mass = masses[j];
    joint.link.com = coms[j];
    joint.link.inertia = 0.01 * Eigen::Matrix3d::Identity();
    joint.lower = -2.5;
    joint.upper = 2.5;
    spec.joints.push_back(joint);
  }
  return spec;
}

TEST(Identification, LevelOnlyDataIsReportedRankDeficientAndTiltsAddCombinations) {
  const Chain<double, Dynamic> nominal(verticalFirstAxisArm());
  RandomChainGenerator random(21);
  const Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(verticalFirstAxisArm(), random));
  const auto level = gravcomp_test::makeHolds(truth, random, 60, 0.0);
  const Result level_only = identify(nominal, level);
  // Level: joint 1 (vertical) carries nothing, and the upper and forearm swing in a vertical plane
  // about parallel axes, which sees each one's first moment in that plane, the forearm's mass at
  // the elbow folded into the upper arm's: 4 combinations. Tilts load joint 1 too: the turret's
  // first moment across its axis, and one sum of the moments along the arm's axes (with the
  // masses offset along them): 6 of 12.
  EXPECT_EQ(level_only.rank, 4);
  EXPECT_TRUE(level_only.rankDeficient());
  EXPECT_EQ(level_only.tilted_holds, 0);
  EXPECT_EQ(level_only.rank, level_only.rank_level);
  EXPECT_TRUE(level_only.tilt_only.empty());
  EXPECT_FALSE(level_only.kept_nominal.empty());
  EXPECT_EQ(static_cast<int>(level_only.kept_nominal.size()), level_only.parameter_count - level_only.rank);
  // Level holds are still predicted exactly; tilted ones are not.
  const auto level_check = gravcomp_test::makeHolds(truth, random, 20, 0.0);
  EXPECT_LE(predictionError(nominal, level_only, level_check, torques(level_check)).worst, 1e-9);
  const auto tilted_check = gravcomp_test::makeHolds(truth, random, 20, 25 * kDeg);
  EXPECT_GT(predictionError(nominal, level_only, tilted_check, torques(tilted_check)).worst, 1e-3);

  std::vector<Hold> both = level;
  const auto tilted = gravcomp_test::makeHolds(truth, random, 60, 25 * kDeg);
  both.insert(both.end(), tilted.begin(), tilted.end());
  const Result with_tilts = identify(nominal, both);
  EXPECT_EQ(with_tilts.rank, 6);
  EXPECT_EQ(with_tilts.rank_level, 4);
  EXPECT_EQ(with_tilts.rank_level, level_only.rank);
  EXPECT_EQ(static_cast<int>(with_tilts.tilt_only.size()), with_tilts.rank - with_tilts.rank_level);
  ASSERT_EQ(static_cast<int>(with_tilts.identified.size()), with_tilts.rank);
  for (const auto& c : with_tilts.identified) {  // noise-free: rounding, but a number
    ASSERT_TRUE(std::isfinite(c.sigma));
    EXPECT_LT(c.sigma, 1e-9);
  }
  EXPECT_GT(with_tilts.condition, 0.0);
  EXPECT_LE(predictionError(nominal, with_tilts, tilted_check, torques(tilted_check)).worst, 1e-9);
  for (const auto& c : with_tilts.tilt_only) EXPECT_NE(c.text, "(none)");
}

TEST(Identification, FewerHoldsThanParametersIsRankDeficientNotAnError) {
  const Chain<double, Dynamic> nominal(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  RandomChainGenerator random(22);
  const auto holds = gravcomp_test::makeHolds(nominal, random, 1, 20 * kDeg);
  const Result result = identify(nominal, holds);
  EXPECT_TRUE(result.rankDeficient());
  EXPECT_EQ(result.rank, 3);  // one pose: its three rows (repeated_holds_test.cpp says why exactly 3)
  EXPECT_TRUE(std::isnan(result.sigma_residual));
  const Result none = identify(nominal, {});
  EXPECT_EQ(none.rank, 0);
  EXPECT_TRUE(none.theta.isApprox(MassIdentifier<Dynamic>(nominal).nominal()));
}

TEST(Identification, NegativeMassesAreHeldAtZeroAndSaid) {
  RandomChainGenerator random(31);
  gravcomp::ChainSpec spec = random.chain(4);
  for (auto& joint : spec.joints) joint.link.mass = std::max(joint.link.mass, 0.5);
  spec.joints.back().type = gravcomp::JointType::Prismatic;  // so the last mass loads a joint by itself
  const Chain<double, Dynamic> nominal(spec);
  // Torques of the truth less a 0.8 kg point mass on the last link, which has 0.5 kg: -0.3 kg there.
  gravcomp::ChainSpec lighter = spec;
  lighter.joints.back().link.mass = 0.5;
  Chain<double, Dynamic> heavier(lighter);
  ASSERT_EQ(heavier.setPayload(3, 0.8, Eigen::Vector3d(0.05, 0.0, 0.0)), Status::Ok);
  const Chain<double, Dynamic> truth(lighter);
  std::vector<Hold> holds = gravcomp_test::makeHolds(truth, random, 120, 25 * kDeg);
  for (Hold& h : holds) {
    const Eigen::Vector3d g = -h.specific_force;
    h.tau = 2.0 * gravcomp::compensation(truth, h.q, g) - gravcomp::compensation(heavier, h.q, g);
  }
  const Result result = identify(nominal, holds);
  ASSERT_EQ(result.fixes.size(), 1u);
  EXPECT_EQ(result.fixes[0].link, 3);
  EXPECT_LT(result.fixes[0].unconstrained_mass, -0.2);
  EXPECT_TRUE(result.fixes[0].changes_fit);
  EXPECT_EQ(result.fixes[0].cause, gravcomp::identification::PhysicalFix::Cause::NegativeMass);
  EXPECT_EQ(result.theta[12], 0.0);
  EXPECT_EQ(result.theta.segment<3>(13).norm(), 0.0);
  for (int j = 0; j < 4; ++j) EXPECT_GE(result.theta[4 * j], 0.0);
}

TEST(Identification, ConstantOffsetsAreIdentifiedWhenAskedFor) {
  RandomChainGenerator random(41);
  const gravcomp::ChainSpec spec = random.chain(5);
  const Chain<double, Dynamic> nominal(spec);
  const Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(spec, random));
  std::vector<Hold> holds = gravcomp_test::makeHolds(truth, random, 200, 25 * kDeg);
  const Eigen::VectorXd offsets = (Eigen::VectorXd(5) << 0.3, -0.2, 0.1, 0.05, -0.4).finished();
  for (Hold& h : holds) h.tau += offsets;
  Settings settings;
  settings.offsets = true;
  const Result result = identify(nominal, holds, settings);
  EXPECT_EQ(result.parameter_count, 25);
  EXPECT_TRUE(gravcomp_test::torquesAgree(Eigen::VectorXd(result.theta.tail(5)), offsets, 1e-8));
  const Result without = identify(nominal, holds);
  EXPECT_EQ(without.parameter_count, 20);
  EXPECT_GT(without.residual_rms, 1e-3);
}

TEST(Identification, MountingAndBiasAreRecoveredFromAnyStart) {
  for (std::uint64_t seed = 51; seed <= 54; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    RandomChainGenerator random(seed);
    const gravcomp::ChainSpec spec = seed == 51 ? gravcomp::raven::spec(gravcomp::raven::Arm::Left) : random.chain(6);
    Chain<double, Dynamic> nominal(spec);
    const Chain<double, Dynamic> truth(gravcomp_test::perturbedSpec(spec, random));
    const Eigen::Matrix3d mounting = random.rotation();  // any size
    const Eigen::Vector3d bias(0.08, -0.05, 0.12);
    const auto holds = gravcomp_test::makeHolds(truth, random, 150, 25 * kDeg, 0.0, mounting, bias);
    gravcomp::identification::MountingSettings ms;
    ms.estimate_bias = true;
    const auto found = gravcomp::identification::estimateMounting(nominal, holds, Settings{}, ms);
    EXPECT_TRUE(found.converged);
    EXPECT_LT(Eigen::AngleAxisd(found.rotation.transpose() * mounting).angle(), 1e-6);
    EXPECT_LT((found.bias - bias).norm(), 1e-5);
    EXPECT_EQ(found.unobservable_rotation, 0);
    const Result result = identify(nominal, holds, Settings{}, found.rotation, found.bias);
    const auto held_out = gravcomp_test::makeHolds(truth, random, 30, 25 * kDeg);
    EXPECT_LE(predictionError(nominal, result, held_out, torques(held_out)).worst, 1e-5 * gravcomp_test::largestTorque(holds));
  }
}

TEST(Identification, LevelOnlyDataCannotTellTheMountingAboutGravity) {
  const gravcomp::ChainSpec spec = gravcomp::raven::spec(gravcomp::raven::Arm::Left);
  Chain<double, Dynamic> nominal(spec);
  RandomChainGenerator random(61);
  const Eigen::Matrix3d mounting = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const auto holds = gravcomp_test::makeHolds(nominal, random, 60, 0.0, 0.0, mounting);
  const auto found = gravcomp::identification::estimateMounting(nominal, holds, Settings{}, {});
  // The holds fix where gravity points in the sensor frame, not the turn about it.
  EXPECT_LT((found.rotation * holds[0].specific_force.normalized() - Eigen::Vector3d::UnitZ()).norm(), 1e-3);
  EXPECT_GE(found.unobservable_rotation, 1);
  // What they cannot see stays as given, with the bias estimated too.
  gravcomp::identification::MountingSettings given;
  given.estimate_bias = true;
  given.initial_rotation = mounting * Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto kept = gravcomp::identification::estimateMounting(nominal, holds, Settings{}, given);
  EXPECT_EQ(kept.unobservable_rotation, 1);
  EXPECT_LE(kept.unobservable_bias, 3);
  // Gravity's direction is right, and the turn left from the given rotation has no part about it.
  const Eigen::Vector3d down = holds[0].specific_force.normalized();
  EXPECT_LT((kept.rotation * down - Eigen::Vector3d::UnitZ()).norm(), 1e-6);
  const Eigen::AngleAxisd left(kept.rotation.transpose() * given.initial_rotation);
  EXPECT_GT(left.angle(), 0.05);
  EXPECT_LT(std::abs(left.angle() * left.axis().dot(down)), 1e-6);
  EXPECT_LT(kept.bias.norm(), 1e-9);
}

TEST(Identification, BadHoldsAreRefusedAndNotCounted) {
  const Chain<double, Dynamic> nominal(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  MassIdentifier<Dynamic> identifier(nominal);
  const Eigen::Vector3d q(0.5, 1.5, 0.4), tau(0.1, 0.2, 0.3), g(0, 0, -9.81);
  EXPECT_EQ(identifier.addHold(Eigen::Vector2d(0.1, 0.2), g, tau), Status::SizeMismatch);
  EXPECT_EQ(identifier.addHold(q, Eigen::Vector3d(0, NAN, -9.81), tau), Status::NonFiniteInput);
  EXPECT_EQ(identifier.addHold(q, g, Eigen::Vector3d(0, INFINITY, 0)), Status::NonFiniteInput);
  EXPECT_EQ(identifier.holdCount(), 0);
  EXPECT_EQ(identifier.addHold(q, g, tau), Status::Ok);
  EXPECT_EQ(identifier.holdCount(), 1);
  identifier.reset();
  EXPECT_EQ(identifier.holdCount(), 0);
  Chain<double, Dynamic> chain(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  EXPECT_THROW(gravcomp::identification::estimateMounting(chain, {}, Settings{}, {}), gravcomp::ArgumentError);
  Hold short_hold;
  short_hold.q = Eigen::Vector2d(0.1, 0.2);
  short_hold.tau = Eigen::Vector2d(0.1, 0.2);
  EXPECT_THROW(gravcomp::identification::estimateMounting(chain, {short_hold}, Settings{}, {}), gravcomp::ArgumentError);
}

TEST(Identification, FixedSizeAndDynamicAgree) {
  const Chain<double, 3> fixed(gravcomp::raven::spec(gravcomp::raven::Arm::Right));
  const Chain<double, Dynamic> dynamic(gravcomp::raven::spec(gravcomp::raven::Arm::Right));
  RandomChainGenerator random(71);
  const auto holds = gravcomp_test::makeHolds(dynamic, random, 30, 20 * kDeg);
  MassIdentifier<3> a(fixed);
  MassIdentifier<Dynamic> b(dynamic);
  for (const Hold& h : holds) {
    ASSERT_EQ(a.addHold(h.q, -h.specific_force, h.tau), Status::Ok);
    ASSERT_EQ(b.addHold(h.q, -h.specific_force, h.tau), Status::Ok);
  }
  EXPECT_TRUE(a.solve().theta.isApprox(b.solve().theta, 1e-12));
}

// Holds added with their regressors from one regressorBatch identify what addHold does, and the
// new entry point refuses what addHold refuses.
TEST(Identification, HoldsWithBatchRegressorsMatchAddHold) {
  RandomChainGenerator random(72);
  const Chain<double, Dynamic> chain(random.chain(6));
  const auto holds = gravcomp_test::makeHolds(chain, random, 60, 25 * kDeg);
  const int n = chain.size(), per_hold = gravcomp::kParametersPerLink * n;
  const Eigen::Index count = static_cast<Eigen::Index>(holds.size());
  Eigen::MatrixXd q(n, count), y(n, per_hold * count);
  Eigen::Matrix3Xd g(3, count);
  for (Eigen::Index k = 0; k < count; ++k) {
    q.col(k) = holds[static_cast<std::size_t>(k)].q;
    g.col(k) = -holds[static_cast<std::size_t>(k)].specific_force;
  }
  gravcomp::BatchWorkspace<double> batch(chain);
  ASSERT_EQ(gravcomp::regressorBatch(chain, batch, q, g, y), Status::Ok);
  MassIdentifier<Dynamic> single(chain), batched(chain);
  for (Eigen::Index k = 0; k < count; ++k) {
    const Hold& h = holds[static_cast<std::size_t>(k)];
    ASSERT_EQ(single.addHold(h.q, g.col(k), h.tau), Status::Ok);
    ASSERT_EQ(batched.addHoldWithRegressor(y.middleCols(per_hold * k, per_hold), g.col(k), h.tau), Status::Ok);
  }
  EXPECT_EQ(batched.holdCount(), single.holdCount());
  EXPECT_EQ(batched.tiltedHoldCount(), single.tiltedHoldCount());
  EXPECT_TRUE(batched.solve().theta.isApprox(single.solve().theta, 1e-9));

  const Eigen::VectorXd tau = holds[0].tau;
  EXPECT_EQ(batched.addHoldWithRegressor(y.leftCols(per_hold - 1), g.col(0), tau), Status::SizeMismatch);
  Eigen::MatrixXd bad = y.leftCols(per_hold);
  bad(1, 2) = NAN;
  EXPECT_EQ(batched.addHoldWithRegressor(bad, g.col(0), tau), Status::NonFiniteInput);
  bad(1, 2) = 1e200;
  EXPECT_EQ(batched.addHoldWithRegressor(bad, g.col(0), tau), Status::BadValue);
  EXPECT_EQ(batched.holdCount(), single.holdCount());
}

TEST(Identification, ExcitingPosesAreWithinTheLimitsAndExcite) {
  const Chain<double, Dynamic> raven(gravcomp::raven::spec(gravcomp::raven::Arm::Left));
  const auto poses = gravcomp::identification::excitingPoses(raven, 4);
  ASSERT_EQ(poses.size(), 4u);
  for (const auto& q : poses) {
    EXPECT_TRUE((q.array() > raven.lowerLimits().array()).all() && (q.array() < raven.upperLimits().array()).all()) << q.transpose();
  }
  EXPECT_TRUE(poses[0].isApprox(gravcomp::identification::excitingPoses(raven, 4)[0]));  // deterministic
  // Holds at the chosen poses identify as much as holds at many random ones.
  RandomChainGenerator random(81);
  const auto many = gravcomp_test::makeHolds(raven, random, 200, 20 * kDeg);
  std::vector<Hold> chosen;
  for (const auto& q : poses)
    for (int k = 0; k < 5; ++k) {
      Hold h;
      h.q = q;
      const Eigen::Vector3d g = gravcomp_test::drawGravity(random, 20 * kDeg);
      h.tau = gravcomp::compensation(raven, q, g);
      h.specific_force = -g;
      chosen.push_back(h);
    }
  EXPECT_EQ(identify(raven, chosen).rank, identify(raven, many).rank);
  // A 7-joint arm with no limits on some joints.
  const Chain<double, Dynamic> seven(random.chain(7));
  for (const auto& q : gravcomp::identification::excitingPoses(seven, 10)) EXPECT_TRUE(q.allFinite());
}

// The identifier keeps a reference to its chain: a temporary one would dangle, so it must not
// compile (with or without settings), while a named chain must.
static_assert(std::is_constructible_v<MassIdentifier<Dynamic>, const Chain<double, Dynamic>&>);
static_assert(std::is_constructible_v<MassIdentifier<3>, const Chain<double, 3>&, const Settings&>);
static_assert(!std::is_constructible_v<MassIdentifier<Dynamic>, Chain<double, Dynamic>&&>);
static_assert(!std::is_constructible_v<MassIdentifier<Dynamic>, Chain<double, Dynamic>&&, const Settings&>);
static_assert(!std::is_constructible_v<MassIdentifier<3>, const Chain<double, 3>&&, const Settings&>);

}  // namespace
