// Bad input to the harness: a clear HarnessError (or MotionError), never a crash.
#include <fstream>

#include <gtest/gtest.h>

#include "gravcomp/simbody/harness.hpp"

namespace {
using gravcomp::simbody::HarnessError;
using gravcomp::simbody::SimbodyArm;

const std::string kRaven = GRAVCOMP_SOURCE_DIR "/urdf/raven_left.urdf";

std::string writeUrdf(const std::string& name, const std::string& body) {
  const std::string path = ::testing::TempDir() + "/" + name + ".urdf";
  std::ofstream(path) << "<?xml version=\"1.0\"?>\n<robot name=\"" << name << "\">\n" << body << "</robot>\n";
  return path;
}

std::string harnessError(const std::string& path, const gravcomp::simbody::HarnessOptions& options = {}) {
  try {
    SimbodyArm arm(path, gravcomp::simbody::BaseTrajectory{}, options);
  } catch (const HarnessError& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    return e.what();
  }
  return "";
}

const char* kLink = "<link name=\"a\"><inertial><mass value=\"1\"/><inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>\n";

TEST(HarnessErrors, UnrepresentableOrBrokenUrdfs) {
  EXPECT_NE(harnessError(::testing::TempDir() + "/nope.urdf").find("cannot be read"), std::string::npos);
  EXPECT_NE(harnessError(writeUrdf("malformed", "<link name=\"a\">")).find("not valid"), std::string::npos);
  const std::string floating = writeUrdf("floating", std::string("<link name=\"base\"/>") + kLink +
      "<joint name=\"free\" type=\"floating\"><parent link=\"base\"/><child link=\"a\"/></joint>\n");
  EXPECT_NE(harnessError(floating).find("free"), std::string::npos);
  const std::string no_joints = writeUrdf("fixed_only", std::string("<link name=\"base\"/>") + kLink +
      "<joint name=\"weld\" type=\"fixed\"><parent link=\"base\"/><child link=\"a\"/></joint>\n");
  EXPECT_NE(harnessError(no_joints).find("no movable joint"), std::string::npos);
  const std::string negative = writeUrdf("negative", "<link name=\"base\"/><link name=\"a\"><inertial><mass value=\"-1\"/>"
      "<inertia ixx=\"0.1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>"
      "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/></joint>\n");
  EXPECT_NE(harnessError(negative).find("'a'"), std::string::npos);
  const std::string triangle = writeUrdf("triangle", "<link name=\"base\"/><link name=\"a\"><inertial><mass value=\"1\"/>"
      "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"/></inertial></link>"
      "<joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child link=\"a\"/></joint>\n");
  gravcomp::simbody::HarnessOptions strict;
  strict.strict = true;
  EXPECT_NE(harnessError(triangle, strict).find("link 'a'"), std::string::npos);
  EXPECT_NE(harnessError(triangle, strict).find("triangle"), std::string::npos);
  gravcomp::simbody::HarnessOptions unknown_tip;
  unknown_tip.tip = "nowhere";
  EXPECT_NE(harnessError(kRaven, unknown_tip).find("nowhere"), std::string::npos);
}

TEST(HarnessErrors, NonPhysicalParameters) {
  gravcomp::simbody::HarnessOptions options;
  options.gravity = std::nan("");
  EXPECT_NE(harnessError(kRaven, options).find("gravity"), std::string::npos);
  options.gravity = -1;
  EXPECT_NE(harnessError(kRaven, options).find("gravity"), std::string::npos);
  EXPECT_THROW(gravcomp::simbody::parseMotion("rock freq=0"), gravcomp::simbody::MotionError);
  EXPECT_THROW(gravcomp::simbody::parseMotion("spin"), gravcomp::simbody::MotionError);

  SimbodyArm arm(kRaven, gravcomp::simbody::parseMotion("still"));
  EXPECT_THROW(arm.holdTorque(0.0, Eigen::VectorXd::Zero(2)), HarnessError);
  EXPECT_THROW(arm.holdTorque(0.0, Eigen::Vector3d(0.1, std::nan(""), 0.3)), HarnessError);
  EXPECT_THROW(arm.holdTorque(std::nan(""), Eigen::Vector3d(0.1, 0.2, 0.3)), HarnessError);
  // The arm still works after rejected calls.
  EXPECT_TRUE(arm.holdTorque(0.0, Eigen::Vector3d(0.5, 1.5, 0.4)).allFinite());
}
}  // namespace
