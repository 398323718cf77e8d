// The features the harness now reads from urdfdom with its own code, against the library on a
// turning base, where rotational inertia matters: an unphysical inertia (repaired by each side's
// own code), axes far from unit length (one near overflow), a folded joint set by hand and a
// mimic of it with a multiplier and an offset.
#include <random>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/simbody/harness.hpp"
#include "gravcomp/urdf.hpp"

namespace {

std::string inertial(const char* xyz, double mass, const char* inertia) {
  return std::string("<inertial><origin xyz=\"") + xyz + "\" rpy=\"0.3 -0.2 0.5\"/><mass value=\"" + std::to_string(mass) +
         "\"/><inertia " + inertia + "/></inertial>";
}

std::string joint(const char* name, const char* type, const char* parent, const char* child, const char* xyz, const char* axis,
                  const std::string& extra = "") {
  return std::string("<joint name=\"") + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" + child +
         "\"/><origin xyz=\"" + xyz + "\" rpy=\"0.1 0.2 -0.3\"/><axis xyz=\"" + axis + "\"/>" + extra + "</joint>";
}

// base -> shoulder (axis 0 0 7) -> upper (unphysical: izz > ixx + iyy) -> elbow (axis 1e300 -1e300 0)
// -> fore -> (fixed) hand, the tip; a finger (folded) on fore and a second finger that mimics it;
// and a body fixed to the base beside the chain, which is the base's, not the arm's.
std::string robot() {
  const char* unit = "ixx=\"0.02\" ixy=\"0.001\" ixz=\"0\" iyy=\"0.03\" iyz=\"0.002\" izz=\"0.04\"";
  return std::string("<robot name=\"own_reading\">") +
         "<link name=\"base\"/>" +
         "<link name=\"upper\">" + inertial("0.1 0.02 0.3", 2.0, "ixx=\"0.01\" ixy=\"0.004\" ixz=\"-0.003\" iyy=\"0.02\" iyz=\"0.001\" izz=\"0.09\"") + "</link>" +
         "<link name=\"fore\">" + inertial("0.2 -0.01 0.05", 1.5, unit) + "</link>" +
         "<link name=\"hand\">" + inertial("0.05 0 0", 0.4, unit) + "</link>" +
         "<link name=\"finger_a\">" + inertial("0.03 0.01 0", 0.2, unit) + "</link>" +
         "<link name=\"finger_b\">" + inertial("0.03 -0.01 0", 0.3, unit) + "</link>" +
         "<link name=\"antenna\">" + inertial("0 0 0.5", 3.0, unit) + "</link>" +
         joint("shoulder", "revolute", "base", "upper", "0 0 0.2", "0 0 7", "<limit lower=\"-3\" upper=\"3\" effort=\"50\" velocity=\"1\"/>") +
         joint("elbow", "continuous", "upper", "fore", "0.4 0 0.1", "1e300 -1e300 0") +
         joint("wrist_mount", "fixed", "fore", "hand", "0.3 0 0", "1 0 0") +
         joint("finger_a_joint", "revolute", "fore", "finger_a", "0.25 0.05 0", "0 2 2", "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>") +
         joint("finger_b_joint", "revolute", "fore", "finger_b", "0.25 -0.05 0", "3 0 4",
               "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/><mimic joint=\"finger_a_joint\" multiplier=\"-2\" offset=\"0.1\"/>") +
         joint("antenna_joint", "fixed", "base", "antenna", "0 0.3 0", "1 0 0") + "</robot>";
}

gravcomp::Chain<double, gravcomp::Dynamic> chainToHand(const std::string& xml) {
  gravcomp::UrdfOptions options;
  options.tip = "hand";
  return gravcomp::Chain<double, gravcomp::Dynamic>(gravcomp::specFromUrdfString(xml, options));
}

// What the library is given, from sensors at B's origin and aligned with B.
gravcomp::BaseMotionState<double> stateAtB(const gravcomp::simbody::SensorReading& reading) {
  gravcomp::BaseMotionState<double> base;  // sensor_position: B's origin
  base.specific_force = reading.specific_force;
  base.angular_velocity = reading.angular_velocity;
  base.angular_acceleration = reading.angular_acceleration;
  return base;
}

TEST(HarnessOwnReading, AxesInertiaRepairFoldedAndMimicJointsAgreeWithTheLibraryOnATurningBase) {
  const std::string xml = robot();
  gravcomp::Chain<double, gravcomp::Dynamic> chain = chainToHand(xml);
  ASSERT_EQ(chain.jointNames(), (std::vector<std::string>{"shoulder", "elbow"}));
  ASSERT_EQ(chain.foldedCount(), 2);
  ASSERT_EQ(chain.setFoldedJoint("finger_a_joint", 0.4), gravcomp::Status::Ok);

  gravcomp::simbody::HarnessOptions options;
  options.tip = "hand";
  options.folded = {{"finger_a_joint", 0.4}};  // the harness applies the mimic rule itself
  for (const char* motion : {"turn rate=0.8 radius=2", "rock axis=[1,2,0.5] min=-10 max=25 freq=0.7 pivot=[0.1,0,0.2]"}) {
    SCOPED_TRACE(motion);
    gravcomp::simbody::SimbodyArm truth(gravcomp::simbody::UrdfDocument{xml, "<own reading>"},
                                        gravcomp::simbody::parseMotion(motion), options);
    ASSERT_EQ(truth.jointNames(), chain.jointNames());
    gravcomp::Workspace<double, gravcomp::Dynamic> workspace(chain);
    std::mt19937 rng(2022);
    std::uniform_real_distribution<double> angle(-2.5, 2.5), time(0.0, 8.0);
    for (int trial = 0; trial < 6; ++trial) {
      const double t = time(rng);
      const Eigen::VectorXd q = Eigen::Vector2d(angle(rng), angle(rng));
      const gravcomp::BaseMotionState<double> base = stateAtB(truth.sensor(t, gravcomp::simbody::SensorMount{}));
      ASSERT_GT(base.angular_velocity.norm(), 0.05) << "the base must turn, or the inertias go unseen";
      Eigen::VectorXd exact(2);
      ASSERT_EQ(gravcomp::exactCompensation(chain, workspace, q, base, exact), gravcomp::Status::Ok);
      const Eigen::VectorXd hold = truth.holdTorque(t, q);
      EXPECT_LE((exact - hold).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, hold.cwiseAbs().maxCoeff()))
          << "t = " << t << "\n  gravcomp " << exact.transpose() << "\n  simbody  " << hold.transpose();
    }
  }
}

// Set by hand to another position, the mimic finger moves with it on both sides, and the hold
// torque changes: the folded positions are not ignored.
TEST(HarnessOwnReading, TheMimicFollowsItsMasterInTheHarness) {
  const std::string xml = robot();
  const Eigen::VectorXd q = Eigen::Vector2d(0.3, -0.7);
  Eigen::VectorXd holds[2];
  for (int k = 0; k < 2; ++k) {
    gravcomp::simbody::HarnessOptions options;
    options.tip = "hand";
    options.folded = {{"finger_a_joint", k == 0 ? -0.6 : 0.9}};
    gravcomp::simbody::SimbodyArm truth(gravcomp::simbody::UrdfDocument{xml, "<own reading>"},
                                        gravcomp::simbody::parseMotion("tilt axis=y deg=30"), options);
    gravcomp::Chain<double, gravcomp::Dynamic> chain = chainToHand(xml);
    ASSERT_EQ(chain.setFoldedJoint("finger_a_joint", options.folded.at("finger_a_joint")), gravcomp::Status::Ok);
    const Eigen::Vector3d gravity = gravcomp::apparentGravity<double>(truth.sensor(0.0, {}).specific_force, Eigen::Matrix3d::Identity());
    holds[k] = truth.holdTorque(0.0, q);
    EXPECT_LE((gravcomp::compensation(chain, q, gravity) - holds[k]).cwiseAbs().maxCoeff(), 1e-9);
  }
  EXPECT_GT((holds[0] - holds[1]).cwiseAbs().maxCoeff(), 1e-3);
}

}  // namespace
