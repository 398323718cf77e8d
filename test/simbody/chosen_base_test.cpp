// Chains that start at a chosen base and carry folded joints, against Simbody built from the same
// URDF by the harness's own code: a mobile manipulator (floating odometry joint, wheels, a
// lifting torso, a head, a 6-DOF arm, a gripper with a mimic finger, two links with unphysical
// inertias) and a dual-arm torso whose chain through the waist carries the other arm and the
// head. Folded joints are moved at run time with Chain::setFoldedJoint and in the harness by
// HarnessOptions::folded; DG must match Simbody's hold torque on translating and tilted bases and
// the exact term on rotating ones (it uses the repaired inertias, as the harness does).

#include <fstream>
#include <map>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/simbody/harness.hpp"
#include "gravcomp/urdf.hpp"
#include "torque_compare.hpp"

namespace {
using gravcomp::simbody::SimbodyArm;
using DynChain = gravcomp::Chain<double, gravcomp::Dynamic>;

const std::string kMobile = GRAVCOMP_SOURCE_DIR "/test/urdf/robots/mobile_manipulator.urdf";
const std::string kDualArm = GRAVCOMP_SOURCE_DIR "/test/urdf/robots/dual_arm_torso.urdf";

::testing::AssertionResult agree(const Eigen::VectorXd& tau, const Eigen::VectorXd& simbody, const char* what) {
  return gravcomp_test::torquesAgree(tau, simbody, 1e-9) << " (" << what << ")";
}

double uniform(std::mt19937& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

// A random position inside each joint's limits (a finite box for continuous joints).
double inside(std::mt19937& rng, double lower, double upper) {
  return uniform(rng, std::max(lower, -3.0), std::min(upper, 3.0));
}

// Random positions for the folded joints that are not mimics, set on the chain; returns them
// for the harness, which applies the mimic rule itself.
std::map<std::string, double> moveFoldedJoints(DynChain& chain, const gravcomp::ChainSpec& spec, std::mt19937& rng) {
  std::map<std::string, double> positions;
  for (int k = 0; k < chain.foldedCount(); ++k) {
    if (chain.foldedIsMimic(k)) continue;
    const auto& joint = spec.folded[static_cast<std::size_t>(k)];
    const double value = inside(rng, joint.lower, joint.upper);
    EXPECT_EQ(chain.setFoldedJoint(chain.foldedName(k), value), gravcomp::Status::Ok);
    positions[chain.foldedName(k)] = value;
  }
  return positions;
}

struct Case {
  std::string urdf, base, tip;
};

// DG under translations and static tilts, the exact term under rotations, at random poses and
// random folded positions.
void checkAgainstSimbody(const Case& c, unsigned seed) {
  SCOPED_TRACE(c.urdf + " base " + c.base + " tip " + c.tip);
  gravcomp::UrdfOptions options;
  options.base = c.base;
  options.tip = c.tip;
  const gravcomp::ChainSpec spec = gravcomp::specFromUrdfFile(c.urdf, options);
  DynChain chain(spec);
  ASSERT_GT(chain.foldedCount(), 0);
  std::mt19937 rng(seed);
  gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
  Eigen::VectorXd tau(chain.size());
  for (const char* motion : {"still", "tilt axis=[1,0.4,0] deg=22", "vehicle axis=[1,1,0] accel=3 brake=6",
                             "rock axis=[0.3,1,0] min=-10 max=15 freq=0.8 pivot=[0.2,0,-0.3]", "turn rate=0.6 radius=2"}) {
    SCOPED_TRACE(motion);
    const bool turns = gravcomp::simbody::parseMotion(motion).turns();
    for (int trial = 0; trial < 3; ++trial) {
      gravcomp::simbody::HarnessOptions harness;
      harness.base = c.base;
      harness.tip = c.tip;
      harness.folded = moveFoldedJoints(chain, spec, rng);
      SimbodyArm truth(c.urdf, gravcomp::simbody::parseMotion(motion), harness);
      ASSERT_EQ(truth.jointNames(), chain.jointNames());
      Eigen::VectorXd q(chain.size());
      for (int i = 0; i < chain.size(); ++i) q[i] = inside(rng, chain.lowerLimits()[i], chain.upperLimits()[i]);
      const double t = uniform(rng, 0.0, 5.0);
      gravcomp::simbody::SensorMount mount;
      mount.position = Eigen::Vector3d(0.1, -0.2, 0.05);
      mount.rotation = gravcomp::rotationFromRpy(0.2, -0.4, 1.0);
      const auto reading = truth.sensor(t, mount);
      const Eigen::VectorXd hold = truth.holdTorque(t, q);
      if (!turns) {
        const Eigen::Vector3d gravity = gravcomp::apparentGravity<double>(reading.specific_force, mount.rotation);
        ASSERT_EQ(gravcomp::compensation(chain, workspace, q, gravity, tau), gravcomp::Status::Ok);
        EXPECT_TRUE(agree(tau, hold, "DG"));
      }
      gravcomp::BaseSensorReadings<double> base;
      base.specific_force = mount.rotation * reading.specific_force;
      base.sensor_position = mount.position;
      base.angular_velocity = mount.rotation * reading.angular_velocity;
      base.angular_acceleration = mount.rotation * reading.angular_acceleration;
      ASSERT_EQ(gravcomp::exactCompensation(chain, workspace, q, base, tau), gravcomp::Status::Ok);
      EXPECT_TRUE(agree(tau, hold, "exact term"));
    }
  }
}

TEST(ChosenBase, MobileManipulatorFromItsBaseLink) {
  checkAgainstSimbody({kMobile, "base_link", "tool_frame"}, 61);
}

TEST(ChosenBase, MobileManipulatorFromItsTorso) {
  checkAgainstSimbody({kMobile, "torso_lift_link", "tool_frame"}, 62);
}

TEST(ChosenBase, DualArmTorsoThroughTheWaist) {
  checkAgainstSimbody({kDualArm, "pedestal", "right_hand"}, 63);
  checkAgainstSimbody({kDualArm, "world", "left_hand"}, 64);
}

TEST(ChosenBase, MovingTheOtherArmChangesTheLoadAsSimbodySays) {
  // The left arm stretched sideways versus hanging: the waist and the right shoulder feel it.
  gravcomp::UrdfOptions options;
  options.base = "pedestal";
  options.tip = "right_hand";
  DynChain chain(gravcomp::specFromUrdfFile(kDualArm, options));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(chain.size(), 0.3);
  const Eigen::Vector3d tilted = gravcomp::levelGravity(9.81) + Eigen::Vector3d(2.0, -1.0, 0.0);
  const Eigen::VectorXd hanging = gravcomp::compensation(chain, q, tilted);
  ASSERT_EQ(chain.setFoldedJoint("left_arm_2_joint", 1.4), gravcomp::Status::Ok);
  ASSERT_EQ(chain.setFoldedJoint("left_arm_4_joint", -0.9), gravcomp::Status::Ok);
  const Eigen::VectorXd stretched = gravcomp::compensation(chain, q, tilted);
  EXPECT_GT(std::abs(stretched[0] - hanging[0]), 0.5) << "the waist must feel the other arm move";

  gravcomp::simbody::HarnessOptions harness;
  harness.base = options.base;
  harness.tip = options.tip;
  harness.folded = {{"left_arm_2_joint", 1.4}, {"left_arm_4_joint", -0.9}};
  SimbodyArm truth(kDualArm, gravcomp::simbody::parseMotion("accel a=[-2,1,0]"), harness);
  EXPECT_TRUE(agree(stretched, truth.holdTorque(1.0, q), "other arm stretched"));
}

TEST(ChosenBase, AMimicFingerFollowsItsMaster) {
  gravcomp::UrdfOptions options;
  options.base = "base_link";
  options.tip = "tool_frame";
  DynChain chain(gravcomp::specFromUrdfFile(kMobile, options));
  const int left = chain.foldedIndex("finger_left_joint"), right = chain.foldedIndex("finger_right_joint");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  EXPECT_TRUE(chain.foldedIsMimic(right));
  EXPECT_EQ(chain.setFoldedJoint(right, 0.01), gravcomp::Status::BadIndex) << "a mimic joint is set by its master";
  ASSERT_EQ(chain.setFoldedJoint(left, 0.035), gravcomp::Status::Ok);
  EXPECT_DOUBLE_EQ(chain.foldedValue(right), 0.035);

  gravcomp::simbody::HarnessOptions harness;
  harness.base = options.base;
  harness.tip = options.tip;
  harness.folded = {{"finger_left_joint", 0.035}};  // the harness applies the mimic rule itself
  SimbodyArm truth(kMobile, gravcomp::simbody::parseMotion("tilt axis=y deg=35"), harness);
  const Eigen::VectorXd q = (Eigen::VectorXd(7) << 0.1, 0.4, -1.0, 0.8, 1.2, -0.7, 0.5).finished();
  const auto reading = truth.sensor(0.0, gravcomp::simbody::SensorMount{});
  EXPECT_TRUE(agree(gravcomp::compensation(chain, q, Eigen::Vector3d(-reading.specific_force)), truth.holdTorque(0.0, q),
                    "fingers open"));
}

TEST(ChosenBase, TheHarnessRefusesFoldedNamesThatAreNot) {
  gravcomp::simbody::HarnessOptions harness;
  harness.base = "base_link";
  harness.tip = "tool_frame";
  harness.folded = {{"arm_2_joint", 0.3}};  // on the chain, not folded
  try {
    SimbodyArm truth(kMobile, gravcomp::simbody::BaseTrajectory{}, harness);
    ADD_FAILURE() << "no error";
  } catch (const gravcomp::simbody::HarnessError& e) {
    EXPECT_NE(std::string(e.what()).find("arm_2_joint"), std::string::npos) << e.what();
  }
}

TEST(ChosenBase, StrictRefusesTheMobileManipulator) {
  gravcomp::simbody::HarnessOptions harness;
  harness.base = "base_link";
  harness.tip = "tool_frame";
  harness.strict = true;
  EXPECT_THROW(SimbodyArm(kMobile, gravcomp::simbody::BaseTrajectory{}, harness), gravcomp::simbody::HarnessError);
}

}  // namespace

namespace {
TEST(ChosenBase, TheHarnessReadsWhatTheLoaderReads) {
  // A link fixed to the base with a negative mass (the base's, so not read) and a massless link
  // with an inertia (nothing to turn) are accepted by both, with the same torques.
  const std::string path = ::testing::TempDir() + "/harness_reads.urdf";
  std::ofstream(path) << "<robot name=\"r\"><link name=\"base\"/>"
                         "<link name=\"plate\"><inertial><mass value=\"-1\"/><inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
                         "<joint name=\"mount\" type=\"fixed\"><parent link=\"base\"/><child link=\"plate\"/></joint>"
                         "<link name=\"l1\"><inertial><origin xyz=\"0.2 0 0\"/><mass value=\"1.5\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>"
                         "<joint name=\"j1\" type=\"revolute\"><parent link=\"plate\"/><child link=\"l1\"/><axis xyz=\"0 1 0\"/>"
                         "<limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/></joint>"
                         "<link name=\"ghost\"><inertial><mass value=\"0\"/><inertia ixx=\"0.5\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>"
                         "<joint name=\"tag\" type=\"fixed\"><parent link=\"l1\"/><child link=\"ghost\"/></joint></robot>";
  const DynChain chain(gravcomp::specFromUrdfFile(path));
  SimbodyArm truth(path, gravcomp::simbody::parseMotion("tilt axis=x deg=30"));
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.6);
  const auto reading = truth.sensor(0.0, gravcomp::simbody::SensorMount{});
  EXPECT_TRUE(agree(gravcomp::compensation(chain, q, Eigen::Vector3d(-reading.specific_force)), truth.holdTorque(0.0, q), "base body"));
}
}  // namespace
