// libgravcomp against Simbody on a moving base: seeded random URDF chains (N = 1..20, revolute,
// continuous and prismatic joints, random axes and offsets, full inertias, folded fixed links)
// under random translations (DG must be exact) and rotations (the exact term must be), and the
// RAVEN arms from their DH tables against Simbody built from their URDF files.
#include <cstdio>
#include <random>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/simbody/harness.hpp"
#include "gravcomp/urdf.hpp"
#include "random_urdf.hpp"

namespace {
using gravcomp::simbody::SimbodyArm;
using DynChain = gravcomp::Chain<double, gravcomp::Dynamic>;

::testing::AssertionResult agree(const Eigen::VectorXd& tau, const Eigen::VectorXd& ref, const char* what) {
  const double scale = std::max(1.0, ref.cwiseAbs().maxCoeff());
  const double error = (tau - ref).cwiseAbs().maxCoeff();
  if (error <= 1e-9 * scale) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": error " << error << " > 1e-9 * " << scale << "\n  gravcomp " << tau.transpose()
                                       << "\n  simbody  " << ref.transpose();
}

std::string vec(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  char text[128];
  std::snprintf(text, sizeof text, "[%.17g,%.17g,%.17g]", u(rng), u(rng), u(rng));
  return text;
}

double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// n values uniform in [lo, hi] from the test's seeded generator (Eigen's Random() is rand(): its
// values depend on what ran before in the same process).
Eigen::VectorXd uniformVector(std::mt19937& rng, int n, double lo, double hi) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = uniform(rng, lo, hi);
  return v;
}

std::string translationSpec(std::mt19937& rng, int pick) {
  char text[256];
  switch (pick % 5) {
    case 0: return "accel a=" + vec(rng, -5, 5);
    case 1:
      std::snprintf(text, sizeof text, "vehicle axis=%s accel=%.17g brake=%.17g", vec(rng, -1, 1).c_str(), uniform(rng, 1, 4), uniform(rng, 3, 8));
      return text;
    case 2: return "elevator";
    case 3:
      std::snprintf(text, sizeof text, "heave amp=[%.17g,0.1] freq=[%.17g,0.7]", uniform(rng, 0.1, 1), uniform(rng, 0.05, 0.5));
      return text;
    default: return "parabolic";
  }
}

std::string rotationSpec(std::mt19937& rng, int pick) {
  char text[256];
  switch (pick % 4) {
    case 0:
      std::snprintf(text, sizeof text, "rock axis=%s min=%.17g max=%.17g freq=%.17g pivot=%s", vec(rng, -1, 1).c_str(),
                    uniform(rng, -20, 0), uniform(rng, 0, 25), uniform(rng, 0.2, 2), vec(rng, -0.5, 0.5).c_str());
      return text;
    case 1:
      std::snprintf(text, sizeof text, "turn rate=%.17g radius=%.17g", uniform(rng, -1, 1), uniform(rng, 0, 10));
      return text;
    case 2: return "ship roll=[6,2] roll_freq=[0.12,0.5] pitch=[3] pitch_freq=[0.2] heave=[1] heave_freq=[0.1]";
    default:
      std::snprintf(text, sizeof text, "tilt axis=%s deg=%.17g pivot=%s", vec(rng, -1, 1).c_str(), uniform(rng, -30, 30),
                    vec(rng, -0.3, 0.3).c_str());
      return text;
  }
}

// Checks one robot under one motion at a few random times and poses.
void checkMotion(const std::string& urdf, const DynChain& chain, const std::string& spec, std::mt19937& rng, bool turns) {
  SCOPED_TRACE("motion: " + spec);
  SimbodyArm truth(urdf, gravcomp::simbody::parseMotion(spec));
  ASSERT_EQ(truth.jointNames(), chain.jointNames());
  gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
  Eigen::VectorXd dg(chain.size()), exact(chain.size());
  for (int trial = 0; trial < 4; ++trial) {
    const double t = uniform(rng, 0.0, 12.0);
    gravcomp::simbody::SensorMount mount;
    mount.position = uniformVector(rng, 3, -0.5, 0.5);
    mount.rotation = gravcomp::rotationFromRpy(uniform(rng, -3, 3), uniform(rng, -1.5, 1.5), uniform(rng, -3, 3));
    const auto reading = truth.sensor(t, mount);
    gravcomp::BaseSensorReadings<double> base;
    base.specific_force = mount.rotation * reading.specific_force;
    base.sensor_position = mount.position;
    base.angular_velocity = mount.rotation * reading.angular_velocity;
    base.angular_acceleration = mount.rotation * reading.angular_acceleration;
    Eigen::VectorXd q(chain.size());
    for (int i = 0; i < chain.size(); ++i) q[i] = uniform(rng, -2.5, 2.5) * (chain.jointType(i) == gravcomp::JointType::Prismatic ? 0.1 : 1.0);
    const Eigen::VectorXd hold = truth.holdTorque(t, q);
    ASSERT_EQ(gravcomp::exactCompensation(chain, workspace, q, base, exact), gravcomp::Status::Ok);
    EXPECT_TRUE(agree(exact, hold, "exact term")) << "t = " << t;
    if (!turns) {
      const Eigen::Vector3d gravity = gravcomp::apparentGravity<double>(reading.specific_force, mount.rotation);
      ASSERT_EQ(gravcomp::compensation(chain, workspace, q, gravity, dg), gravcomp::Status::Ok);
      EXPECT_TRUE(agree(dg, hold, "DG")) << "t = " << t;
    }
  }
}

TEST(HarnessVsLibrary, RandomChainsOnMovingBases) {
  for (int n = 1; n <= 20; ++n) {
    const unsigned seed = 9000u + static_cast<unsigned>(n);
    SCOPED_TRACE("seed " + std::to_string(seed) + ", N = " + std::to_string(n));
    gravcomp::testing::RandomUrdfGenerator generator(seed);
    const auto robot = generator.make(n);
    const std::string path = gravcomp::testing::RandomUrdfGenerator::write(robot, ::testing::TempDir() + "/random_" + std::to_string(n) + ".urdf");
    const DynChain chain(gravcomp::specFromUrdfFile(path));
    ASSERT_EQ(chain.size(), n);
    std::mt19937 rng(seed);
    checkMotion(path, chain, translationSpec(rng, n), rng, false);
    checkMotion(path, chain, rotationSpec(rng, n), rng, true);
    checkMotion(path, chain, rotationSpec(rng, n + 1) + " " , rng, true);
  }
}

TEST(HarnessVsLibrary, StaticTiltsAndTranslationsNeedNoGyro) {
  // Composite: a static tilt about a skew axis plus a vehicle; DG alone is exact.
  SCOPED_TRACE("seed 4242");
  gravcomp::testing::RandomUrdfGenerator generator(4242);
  const auto robot = generator.make(6);
  const std::string path = gravcomp::testing::RandomUrdfGenerator::write(robot, ::testing::TempDir() + "/tilted.urdf");
  const DynChain chain(gravcomp::specFromUrdfFile(path));
  std::mt19937 rng(4242);
  const std::string spec = "tilt axis=[1,2,0] deg=17 pivot=[0.2,0,0.1]";
  SimbodyArm truth(path, gravcomp::simbody::parseMotions({spec, "vehicle axis=x"}));
  gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
  Eigen::VectorXd dg(chain.size());
  for (double t : {0.5, 2.0, 5.0, 8.0}) {
    const auto reading = truth.sensor(t, gravcomp::simbody::SensorMount{});
    const Eigen::VectorXd q = uniformVector(rng, chain.size(), -1.0, 1.0);
    EXPECT_EQ(gravcomp::compensation(chain, workspace, q, Eigen::Vector3d(-reading.specific_force), dg), gravcomp::Status::Ok);
    EXPECT_TRUE(agree(dg, truth.holdTorque(t, q), "DG on a tilted vehicle")) << "t = " << t;
  }
}

TEST(HarnessVsLibrary, RavenDhArmsMatchSimbodyFromTheirUrdf) {
  for (const auto& [arm, file] : {std::pair{gravcomp::raven::Arm::Left, "raven_left.urdf"},
                                  std::pair{gravcomp::raven::Arm::Right, "raven_right.urdf"}}) {
    SCOPED_TRACE(file);
    const std::string path = std::string(GRAVCOMP_SOURCE_DIR "/urdf/") + file;
    const auto chain = gravcomp::raven::chain(arm);
    gravcomp::Workspace<double, 3> workspace(chain);
    for (const char* spec : {"still", "tilt axis=x deg=20", "tilt axis=y deg=25", "rock axis=x min=10 max=20 freq=1", "ship",
                             "accel a=[1,-2,0.5]"}) {
      SCOPED_TRACE(spec);
      SimbodyArm truth(path, gravcomp::simbody::parseMotion(spec));
      ASSERT_EQ(truth.jointNames(), chain.jointNames());
      std::mt19937 rng(7);
      for (int k = 0; k < 10; ++k) {
        const Eigen::Vector3d q(uniform(rng, 0, M_PI / 2), uniform(rng, M_PI / 4, 3 * M_PI / 4), uniform(rng, 0.23, 0.56));
        const double t = uniform(rng, 0, 5);
        gravcomp::simbody::SensorMount mount;
        mount.position = Eigen::Vector3d(0.1, -0.05, -0.2);
        const auto reading = truth.sensor(t, mount);
        gravcomp::BaseSensorReadings<double> base;
        base.specific_force = reading.specific_force;
        base.sensor_position = mount.position;
        base.angular_velocity = reading.angular_velocity;
        base.angular_acceleration = reading.angular_acceleration;
        Eigen::Vector3d exact;
        EXPECT_EQ(gravcomp::exactCompensation(chain, workspace, q, base, exact), gravcomp::Status::Ok);
        EXPECT_TRUE(agree(exact, truth.holdTorque(t, q), "RAVEN exact term"));
      }
    }
  }
}
}  // namespace

namespace {
TEST(HarnessVsLibrary, SimbodyGravityForcesEqualTheHoldTorqueAtRest) {
  SCOPED_TRACE("seed 31337");
  gravcomp::testing::RandomUrdfGenerator generator(31337);
  std::mt19937 rng(31337);
  const std::string path = gravcomp::testing::RandomUrdfGenerator::write(generator.make(9), ::testing::TempDir() + "/gravity9.urdf");
  SimbodyArm truth(path, gravcomp::simbody::parseMotion("still"));
  const DynChain chain(gravcomp::specFromUrdfFile(path));
  Eigen::VectorXd tau(9), ours(9);
  gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd q = uniformVector(rng, 9, -1.0, 1.0);
    truth.gravityCompensation(0.0, q, tau);
    EXPECT_TRUE(agree(tau, truth.holdTorque(0.0, q), "J^T gravity vs inverse dynamics"));
    EXPECT_EQ(gravcomp::compensation(chain, workspace, q, gravcomp::levelGravity(), ours), gravcomp::Status::Ok);
    EXPECT_TRUE(agree(ours, tau, "gravcomp vs Simbody J^T gravity"));
  }
  Eigen::VectorXd wrong(3);
  EXPECT_THROW(truth.gravityCompensation(0.0, Eigen::VectorXd::Zero(9), wrong), gravcomp::simbody::HarnessError);
}
}  // namespace
