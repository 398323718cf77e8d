// The URDF loader on files as people write them and as an attacker would: inertias gravity
// compensation never uses (repaired with a warning, or refused with strict), loops of joints,
// self-loops, a 100 000-link branch, a device as a file, huge and tiny numbers, a chosen base,
// floating joints off the chain, and folded joints moved at run time against the same joint
// welded at that position.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"

namespace {

using gravcomp::ChainSpec;
using gravcomp::UrdfError;
using gravcomp::UrdfOptions;
using DynChain = gravcomp::Chain<double, gravcomp::Dynamic>;

const std::string kMobile = GRAVCOMP_SOURCE_DIR "/test/urdf/robots/mobile_manipulator.urdf";
const std::string kDualArm = GRAVCOMP_SOURCE_DIR "/test/urdf/robots/dual_arm_torso.urdf";
const std::string kQuadruped = GRAVCOMP_SOURCE_DIR "/test/urdf/robots/quadruped_arm.urdf";

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

std::string inertial(double mass, const std::string& moments, const std::string& com = "0.1 0 0") {
  std::istringstream in(moments);
  std::string ixx, iyy, izz;
  in >> ixx >> iyy >> izz;
  return "<inertial><origin xyz=\"" + com + "\"/><mass value=\"" + std::to_string(mass) + "\"/><inertia ixx=\"" + ixx +
         "\" ixy=\"0\" ixz=\"0\" iyy=\"" + iyy + "\" iyz=\"0\" izz=\"" + izz + "\"/></inertial>";
}
std::string link(const std::string& name, const std::string& body = "") {
  return "<link name=\"" + name + "\">" + body + "</link>\n";
}
std::string massive(const std::string& name) { return link(name, inertial(1.0, "0.01 0.01 0.01")); }
std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& axis = "0 1 0", const std::string& origin = "0 0 0.2", const std::string& rpy = "0 0 0") {
  std::string out = "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
                    child + "\"/><origin xyz=\"" + origin + "\" rpy=\"" + rpy + "\"/>";
  if (type != "fixed" && type != "floating") out += "<axis xyz=\"" + axis + "\"/>";
  if (type == "revolute" || type == "prismatic") out += "<limit lower=\"-2\" upper=\"2\" effort=\"10\" velocity=\"1\"/>";
  return out + "</joint>\n";
}
std::string robot(const std::string& body) { return "<robot name=\"r\">\n" + body + "</robot>\n"; }

// Parses and returns the error's text; fails the test if there is none or it spans lines.
std::string errorOf(const std::string& xml, const UrdfOptions& options = {}) {
  try {
    gravcomp::specFromUrdfString(xml, options, "test.urdf");
  } catch (const UrdfError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_TRUE(contains(message, "test.urdf")) << message;
    return message;
  }
  ADD_FAILURE() << "no error";
  return {};
}

std::string errorOfFile(const std::string& path, const UrdfOptions& options = {}) {
  try {
    gravcomp::specFromUrdfFile(path, options);
  } catch (const UrdfError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    return message;
  }
  ADD_FAILURE() << "no error for " << path;
  return {};
}

std::string tempFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/robustness_" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

UrdfOptions strict() {
  UrdfOptions options;
  options.strict = true;
  return options;
}

// ---- inertias ------------------------------------------------------------------------------------

const std::string kTwoLinkArm = link("base") + joint("j1", "revolute", "base", "l1", "0 0 1") + massive("l1") +
                                joint("j2", "revolute", "l1", "l2") + massive("l2");

TEST(UrdfInertia, TriangleBreakingInertiaOffTheBaseLoadsWithAWarning) {
  // The PR2's sensor_mount_link: principal moments 0.001, 0.001, 0.01.
  const std::string xml = robot(kTwoLinkArm + joint("mount", "fixed", "l2", "sensor_mount_link", "", "0.05 0 0.1") +
                                link("sensor_mount_link", inertial(0.2, "0.001 0.001 0.01")));
  const ChainSpec spec = gravcomp::specFromUrdfString(xml);
  ASSERT_EQ(spec.warnings.size(), 1u);
  EXPECT_TRUE(contains(spec.warnings[0], "sensor_mount_link")) << spec.warnings[0];
  EXPECT_TRUE(contains(spec.warnings[0], "triangle")) << spec.warnings[0];
  EXPECT_EQ(gravcomp::inertiaProblem(spec.joints[1].link.inertia), "") << "the repaired inertia is physical";
  // The same torques as the file with a physical inertia there: G never reads it.
  const ChainSpec fixed = gravcomp::specFromUrdfString(robot(kTwoLinkArm + joint("mount", "fixed", "l2", "sensor_mount_link", "", "0.05 0 0.1") +
                                                               link("sensor_mount_link", inertial(0.2, "0.004 0.004 0.007"))));
  const Eigen::Vector2d q(0.3, -1.1);
  const Eigen::Vector3d g(1.0, -2.0, -9.0);
  EXPECT_LT((gravcomp::compensation(DynChain(spec), q, g) - gravcomp::compensation(DynChain(fixed), q, g)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_TRUE(contains(errorOf(xml, strict()), "sensor_mount_link"));
  EXPECT_TRUE(contains(errorOf(xml, strict()), "triangle"));
}

TEST(UrdfInertia, NegativeMomentOffTheBaseLoadsWithAWarning) {
  // TIAGo's base_antenna_left_link: a principal moment of -3.53486e-08.
  const std::string xml = robot(kTwoLinkArm + joint("antenna", "fixed", "l1", "antenna_link", "", "0 0.1 0.1") +
                                link("antenna_link", inertial(0.01, "2.4e-6 -3.53486e-08 2.1e-6")));
  const ChainSpec spec = gravcomp::specFromUrdfString(xml);
  ASSERT_EQ(spec.warnings.size(), 1u);
  EXPECT_TRUE(contains(spec.warnings[0], "antenna_link"));
  EXPECT_TRUE(contains(spec.warnings[0], "negative principal moment"));
  EXPECT_NO_THROW(DynChain{spec});
  EXPECT_TRUE(contains(errorOf(xml, strict()), "antenna_link"));
}

TEST(UrdfInertia, RoundingNoisePassesSilently) {
  // -1e-12 against a trace of 0.03: noise in an exported file, not a model error.
  const std::string xml = robot(kTwoLinkArm + joint("cap", "fixed", "l2", "cap_link") + link("cap_link", inertial(0.1, "0.01 -1e-12 0.01")));
  EXPECT_TRUE(gravcomp::specFromUrdfString(xml).warnings.empty());
  EXPECT_NO_THROW(gravcomp::specFromUrdfString(xml, strict()));
}

TEST(UrdfInertia, TheRootLinkIsNotReadAtAll) {
  // A quadruped's root link 'base', principal moments -1.3e-22, 2.2e-22, 3e-06.
  UrdfOptions options;
  options.tip = "arm_tool_link";
  const ChainSpec spec = gravcomp::specFromUrdfFile(kQuadruped, options);
  EXPECT_EQ(spec.joints.size(), 4u);
  EXPECT_TRUE(spec.warnings.empty()) << spec.warnings.front();
  options.strict = true;
  EXPECT_TRUE(contains(errorOfFile(kQuadruped, options), "'base'"));
  // Nor is a negative mass beside the base (it cannot load the chain).
  const std::string beside = robot(kTwoLinkArm + joint("bumper", "fixed", "base", "bumper_link") +
                                   link("bumper_link", inertial(-3.0, "0.01 0.01 0.01")));
  EXPECT_NO_THROW(gravcomp::specFromUrdfString(beside));
  EXPECT_TRUE(contains(errorOf(beside, strict()), "bumper_link"));
}

TEST(UrdfInertia, NegativeAndNonFiniteMassesStayErrors) {
  for (const std::string mass : {"-0.5", "nan", "inf"}) {
    const std::string xml = robot(kTwoLinkArm + joint("w", "fixed", "l2", "bad") +
                                  "<link name=\"bad\"><inertial><mass value=\"" + mass +
                                  "\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n");
    EXPECT_TRUE(contains(errorOf(xml), "bad")) << mass;
  }
}

TEST(UrdfInertia, NearestPhysicalInertiaFollowsItsStatedRule) {
  // Triangle: 1, 1, 5 -> excess 3, each moved by 1: 2, 2, 4.
  const Eigen::Matrix3d r = gravcomp::rotationFromRpy(0.3, -0.7, 1.9);
  const Eigen::Matrix3d bad = r * Eigen::Vector3d(1, 1, 5).asDiagonal() * r.transpose();
  const Eigen::Matrix3d expected = r * Eigen::Vector3d(2, 2, 4).asDiagonal() * r.transpose();
  EXPECT_LT((gravcomp::nearestPhysicalInertia(bad) - expected).cwiseAbs().maxCoeff(), 1e-12);
  // Negative moments clamp to zero first: -1, 2, 2 -> 0, 2, 2 (physical: a thin disc).
  EXPECT_LT((gravcomp::nearestPhysicalInertia(Eigen::Vector3d(-1, 2, 2).asDiagonal()) -
             Eigen::Matrix3d(Eigen::Vector3d(0, 2, 2).asDiagonal())).cwiseAbs().maxCoeff(), 1e-12);
  // A physical inertia comes back bit for bit.
  const Eigen::Matrix3d good = r * Eigen::Vector3d(1, 2, 2.5).asDiagonal() * r.transpose();
  EXPECT_EQ(gravcomp::nearestPhysicalInertia(good), good);
}

// ---- loops, sizes, numbers --------------------------------------------------------------------

TEST(UrdfLoops, AJointBackToAnAncestorIsOneLine) {
  const std::string xml = robot(link("base") + massive("a") + massive("b") + joint("j1", "revolute", "base", "a") +
                                joint("j2", "revolute", "a", "b") + joint("back", "fixed", "b", "a"));
  const std::string message = errorOf(xml);
  EXPECT_TRUE(contains(message, "'a'")) << message;
  EXPECT_TRUE(contains(message, "loop")) << message;
}

TEST(UrdfLoops, ASelfLoopIsOneLine) {
  const std::string xml = robot(link("base") + massive("a") + joint("j1", "revolute", "base", "a") + joint("me", "fixed", "a", "a"));
  const std::string message = errorOf(xml);
  EXPECT_TRUE(contains(message, "'me'")) << message;
  EXPECT_TRUE(contains(message, "itself")) << message;
}

TEST(UrdfLoops, ALoopCutOffFromTheRootIsOneLine) {
  const std::string xml = robot(link("base") + massive("c") + massive("a") + massive("b") + joint("j1", "revolute", "base", "c") +
                                joint("j2", "revolute", "a", "b") + joint("back", "fixed", "b", "a"));
  const std::string message = errorOf(xml);
  EXPECT_TRUE(contains(message, "a -> b -> a") || contains(message, "b -> a -> b")) << message;
}

TEST(UrdfLoops, AHundredThousandLinkFixedSideBranchLoads) {
  // Deep enough to overflow the stack of any recursive walk; each link 10 g, 1 mm further out.
  constexpr int kLinks = 100000;
  std::string xml = "<robot name=\"deep\">" + link("base") + link("l1", inertial(1.0, "0.01 0.01 0.01", "0 0 0")) +
                    joint("j1", "revolute", "base", "l1", "0 1 0", "0 0 0") + link("tool") +
                    joint("tool_joint", "fixed", "l1", "tool", "", "0.3 0 0");
  xml.reserve(xml.size() + kLinks * 260);
  std::string parent = "l1";
  for (int k = 0; k < kLinks; ++k) {
    const std::string name = "s" + std::to_string(k);
    xml += link(name, "<inertial><mass value=\"0.00001\"/><inertia ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial>");
    xml += "<joint name=\"f" + std::to_string(k) + "\" type=\"fixed\"><parent link=\"" + parent + "\"/><child link=\"" + name +
           "\"/><origin xyz=\"0.00001 0 0\"/></joint>\n";
    parent = name;
  }
  xml += "</robot>\n";
  UrdfOptions options;
  options.tip = "tool";
  const ChainSpec spec = gravcomp::specFromUrdfString(xml, options, "deep.urdf");
  ASSERT_EQ(spec.joints.size(), 1u);
  // 100 000 point masses of 1e-5 kg at x = 1e-5 k, k = 1..100000: first moment 1e-10 * n(n+1)/2.
  const double first_moment = 1e-10 * 0.5 * kLinks * (kLinks + 1.0);
  const DynChain chain(spec);
  EXPECT_NEAR(chain.mass(0), 1.0 + kLinks * 1e-5, 1e-9);
  const Eigen::VectorXd tau = gravcomp::compensation(chain, Eigen::VectorXd::Zero(1), gravcomp::levelGravity(10.0));
  EXPECT_NEAR(tau[0], -10.0 * first_moment, 1e-6);  // about y: x out, gravity down
}

// A 300 000-link line, written tersely. urdfdom's links own their children, so releasing such a
// model naively nests one call per link; a bad joint at the end makes urdfdom itself release a
// half-built one.
std::string longLine(int links, const std::string& last_joint) {
  std::string xml = "<robot name=\"line\">" + link("base") + link("l1", inertial(1.0, "0.01 0.01 0.01")) +
                    joint("j1", "revolute", "base", "l1");
  xml.reserve(xml.size() + static_cast<std::size_t>(links) * 90);
  std::string parent = "l1";
  for (int k = 0; k < links; ++k) {
    const std::string name = "s" + std::to_string(k);
    xml += "<link name=\"" + name + "\"/><joint name=\"f" + std::to_string(k) + "\" type=\"fixed\"><parent link=\"" + parent +
           "\"/><child link=\"" + name + "\"/></joint>\n";
    parent = name;
  }
  return xml + last_joint + "</robot>\n";
}

TEST(UrdfLoops, AThreeHundredThousandLinkLineIsReleasedWithoutRecursion) {
  EXPECT_EQ(gravcomp::specFromUrdfString(longLine(300000, ""), {}, "line.urdf").joints.size(), 1u);
  const std::string broken = longLine(300000, "<joint name=\"bad\" type=\"fixed\"><parent link=\"s7\"/><child link=\"nowhere\"/></joint>");
  EXPECT_TRUE(contains(errorOf(broken), "nowhere"));
}

TEST(UrdfFiles, DeeplyNestedXmlIsRefusedBeforeTheXmlParserRecursesIntoIt) {
  std::string xml = "<robot name=\"x\">";
  for (int k = 0; k < 50000; ++k) xml += "<x>";
  for (int k = 0; k < 50000; ++k) xml += "</x>";
  const std::string message = errorOf(xml + "</robot>");
  EXPECT_TRUE(contains(message, "nests 50001 elements")) << message;
}

TEST(UrdfFiles, ADeviceThatNeverEndsIsRefusedAtOnce) {
  EXPECT_TRUE(contains(errorOfFile("/dev/zero"), "NUL"));
  EXPECT_TRUE(contains(errorOfFile(tempFile("nul.urdf", std::string("<robot name=\"x\">\0</robot>", 25))), "offset 16"));
}

TEST(UrdfFiles, ControlCharactersInNamesStayOnOneLine) {
  const std::string xml = robot(link("base") + massive("l&#10;1") + "<joint name=\"j&#10;1\" type=\"floating\"><parent link=\"base\"/><child link=\"l&#10;1\"/></joint>\n");
  const std::string message = errorOf(xml);
  EXPECT_TRUE(contains(message, "j\\n1")) << message;
}

TEST(UrdfNumbers, HugeAxesNormalizeAndTinyNumbersAreNumbers) {
  const std::string huge = robot(link("base") + massive("l1") + joint("j1", "revolute", "base", "l1", "1e308 1e308 0"));
  const ChainSpec spec = gravcomp::specFromUrdfString(huge);
  EXPECT_LT((spec.joints[0].axis - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 1e-15);
  const std::string tiny = robot(link("base") + link("l1", inertial(1.0, "1e-320 1e-320 1e-320")) +
                                 joint("j1", "revolute", "base", "l1", "0 1e-320 0"));
  const ChainSpec tiny_spec = gravcomp::specFromUrdfString(tiny);
  EXPECT_LT((tiny_spec.joints[0].axis - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_TRUE(tiny_spec.warnings.empty());
}

// ---- base, floating joints, folded joints ---------------------------------------------------------

TEST(UrdfBase, AChosenBaseStartsTheChainAndOwnsWhatIsFixedToIt) {
  UrdfOptions options;
  options.base = "torso_lift_link";
  options.tip = "tool_frame";
  const ChainSpec spec = gravcomp::specFromUrdfFile(kMobile, options);
  EXPECT_EQ(spec.base_name, "torso_lift_link");
  EXPECT_EQ(spec.tip_name, "tool_frame");
  ASSERT_EQ(spec.joints.size(), 6u);
  EXPECT_EQ(spec.joints[0].name, "arm_1_joint");
  // The head and the antenna are on the base now: no folded head, no inertia warnings.
  for (const auto& folded : spec.folded) EXPECT_FALSE(contains(folded.name, "head")) << folded.name;
  for (const std::string& warning : spec.warnings) EXPECT_FALSE(contains(warning, "inertia")) << warning;
}

TEST(UrdfBase, FloatingJointsOffThePathDoNotStopLoading) {
  UrdfOptions options;
  options.base = "base_link";
  options.tip = "tool_frame";
  const ChainSpec spec = gravcomp::specFromUrdfFile(kMobile, options);  // odom -> base_footprint is floating
  EXPECT_EQ(spec.joints.size(), 7u);
  // From the root, the floating joint is on the path: an error that names it and suggests a base.
  options.base.clear();
  const std::string message = errorOfFile(kMobile, options);
  EXPECT_TRUE(contains(message, "odom_to_base")) << message;
  EXPECT_TRUE(contains(message, "floating")) << message;
  EXPECT_TRUE(contains(message, "base_footprint")) << message;
  // Below the chain, a floating joint holds its subtree rigid, with a warning.
  const std::string xml = robot(kTwoLinkArm + "<joint name=\"loose\" type=\"floating\"><parent link=\"l2\"/><child link=\"ball\"/></joint>" +
                                massive("ball"));
  const ChainSpec loose = gravcomp::specFromUrdfString(xml, UrdfOptions{"l2", "", false});
  ASSERT_EQ(loose.warnings.size(), 1u);
  EXPECT_TRUE(contains(loose.warnings[0], "loose"));
  EXPECT_NEAR(loose.joints[1].link.mass, 2.0, 1e-15);
  EXPECT_TRUE(contains(errorOf(xml, UrdfOptions{"l2", "", true}), "loose"));
}

TEST(UrdfBase, BadBasesAndTipsAreNamed) {
  UrdfOptions options;
  options.base = "no_such_link";
  EXPECT_TRUE(contains(errorOfFile(kDualArm, options), "no_such_link"));
  options.base = "right_arm_3_link";
  options.tip = "left_hand";
  const std::string message = errorOfFile(kDualArm, options);
  EXPECT_TRUE(contains(message, "not below")) << message;
  options.tip.clear();  // below right_arm_3_link there is one branch: the rest of the right arm
  EXPECT_EQ(gravcomp::specFromUrdfFile(kDualArm, options).joints.size(), 4u);
}

TEST(UrdfFolded, AFoldedJointMovedEqualsThatJointWeldedThere) {
  // The side link on a revolute joint about z at 0.8 rad, versus a fixed joint turned by 0.8 rad.
  const auto arm = [](const std::string& side_joint) {
    return robot(kTwoLinkArm + side_joint + link("side", inertial(2.0, "0.02 0.03 0.04", "0.3 0.1 0")));
  };
  const UrdfOptions to_l2{"l2", "", false};
  const ChainSpec folded = gravcomp::specFromUrdfString(arm(joint("side_joint", "revolute", "l1", "side", "0 0 1", "0.1 0 0.05")), to_l2);
  const ChainSpec welded = gravcomp::specFromUrdfString(arm(joint("side_joint", "fixed", "l1", "side", "", "0.1 0 0.05", "0 0 0.8")), to_l2);
  ASSERT_EQ(folded.folded.size(), 1u);
  DynChain moving(folded);
  const DynChain reference(welded);
  ASSERT_EQ(moving.setFoldedJoint("side_joint", 0.8), gravcomp::Status::Ok);
  gravcomp::Workspace<double, gravcomp::Dynamic> ws_moving(moving), ws_reference(reference);
  Eigen::VectorXd a(2), b(2);
  gravcomp::BaseSensorReadings<double> base;
  base.specific_force = Eigen::Vector3d(1.0, 2.0, 9.0);
  base.angular_velocity = Eigen::Vector3d(0.3, -0.2, 0.5);
  base.angular_acceleration = Eigen::Vector3d(-1.0, 0.4, 0.2);
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.7, -1.3), Eigen::Vector2d(-2.0, 0.4)}) {
    EXPECT_EQ(gravcomp::compensation(moving, ws_moving, q, Eigen::Vector3d(0.5, -1.0, -9.8), a), gravcomp::Status::Ok);
    EXPECT_EQ(gravcomp::compensation(reference, ws_reference, q, Eigen::Vector3d(0.5, -1.0, -9.8), b), gravcomp::Status::Ok);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12) << a.transpose() << " vs " << b.transpose();
    EXPECT_EQ(gravcomp::exactCompensation(moving, ws_moving, q, base, a), gravcomp::Status::Ok);  // the inertia moves with the body too
    EXPECT_EQ(gravcomp::exactCompensation(reference, ws_reference, q, base, b), gravcomp::Status::Ok);
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12) << a.transpose() << " vs " << b.transpose();
  }
  // Bad requests leave the chain as it was.
  EXPECT_EQ(moving.setFoldedJoint("nope", 0.1), gravcomp::Status::BadIndex);
  EXPECT_EQ(moving.setFoldedJoint(7, 0.1), gravcomp::Status::BadIndex);
  EXPECT_EQ(moving.setFoldedJoint("side_joint", std::nan("")), gravcomp::Status::BadValue);
  EXPECT_EQ(moving.foldedValue(0), 0.8);
}

TEST(UrdfFolded, MimicsFollowTheirFirstMasterAndLoopsAreRefused) {
  const auto mimic = [](const std::string& name, const std::string& parent, const std::string& child, const std::string& master,
                        const std::string& multiplier, const std::string& offset) {
    return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" + child +
           "\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/>"
           "<mimic joint=\"" + master + "\" multiplier=\"" + multiplier + "\" offset=\"" + offset + "\"/></joint>\n";
  };
  // m2 is set on its own; m1 = 2 m2 + 0.1; f = -1 m1 + 0.3 = -2 m2 + 0.2.
  const std::string body = kTwoLinkArm + joint("m2", "revolute", "l2", "a", "0 0 1", "0.1 0 0") + massive("a") +
                           mimic("m1", "l2", "b", "m2", "2", "0.1") + massive("b") + mimic("f", "l2", "c", "m1", "-1", "0.3") + massive("c");
  const UrdfOptions to_l2{"l2", "", false};
  const ChainSpec spec = gravcomp::specFromUrdfString(robot(body), to_l2);
  DynChain chain(spec);
  ASSERT_EQ(chain.foldedCount(), 3);
  EXPECT_EQ(chain.setFoldedJoint("m2", 0.5), gravcomp::Status::Ok);
  EXPECT_DOUBLE_EQ(chain.foldedValue(chain.foldedIndex("m1")), 1.1);
  EXPECT_DOUBLE_EQ(chain.foldedValue(chain.foldedIndex("f")), -0.8);
  EXPECT_EQ(chain.setFoldedJoint("m1", 0.0), gravcomp::Status::BadIndex);
  // A mimic of a chain joint, of itself, or a loop of mimics: refused, naming the joint.
  EXPECT_TRUE(contains(errorOf(robot(kTwoLinkArm + mimic("follows_j2", "l1", "d", "j2", "1", "0") + massive("d")), to_l2), "follows_j2"));
  EXPECT_TRUE(contains(errorOf(robot(kTwoLinkArm + mimic("me", "l2", "d", "me", "1", "0.4") + massive("d")), to_l2), "loop"));
  EXPECT_TRUE(contains(errorOf(robot(kTwoLinkArm + mimic("ja", "l2", "d", "jb", "1", "0") + massive("d") +
                                     mimic("jb", "l2", "e", "ja", "1", "0.2") + massive("e")), to_l2), "loop"));
}

TEST(UrdfFolded, TheDefaultTipStopsAtAFloatingJoint) {
  // A floating object hangs from the last link: held rigid with a warning, not followed as the tip.
  const ChainSpec spec = gravcomp::specFromUrdfString(
      robot(kTwoLinkArm + "<joint name=\"held\" type=\"floating\"><parent link=\"l2\"/><child link=\"object\"/></joint>" +
            massive("object")));
  EXPECT_EQ(spec.tip_name, "l2");
  ASSERT_EQ(spec.warnings.size(), 1u);
  EXPECT_TRUE(contains(spec.warnings[0], "held"));
  EXPECT_NEAR(spec.joints[1].link.mass, 2.0, 1e-15);
}

TEST(UrdfFolded, TheOtherArmOfATorsoIsKeptAsNestedBodies) {
  UrdfOptions options;
  options.base = "pedestal";
  options.tip = "right_hand";
  const ChainSpec spec = gravcomp::specFromUrdfFile(kDualArm, options);
  ASSERT_EQ(spec.joints.size(), 8u);
  ASSERT_EQ(spec.folded.size(), 9u);  // 7 left-arm joints and the head's 2
  for (std::size_t f = 0; f < spec.folded.size(); ++f) {
    EXPECT_EQ(spec.folded[f].chain_link, 0) << spec.folded[f].name << " hangs from the torso";
    EXPECT_LT(spec.folded[f].parent, static_cast<int>(f)) << "parents come first";
  }
  EXPECT_EQ(spec.warnings.size(), 2u) << "one warning per folded subtree";
}

}  // namespace

namespace {
TEST(UrdfLimits, EffortAndVelocityAreReadAndMissingOnesAreInfinite) {
  const std::string xml = robot(link("base") + massive("l1") + massive("l2") +
                                "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"l1\"/><axis xyz=\"0 0 1\"/>"
                                "<limit lower=\"-1\" upper=\"1\" effort=\"35\" velocity=\"2.5\"/></joint>"
                                "<joint name=\"j2\" type=\"continuous\"><parent link=\"l1\"/><child link=\"l2\"/><axis xyz=\"0 1 0\"/></joint>");
  const ChainSpec spec = gravcomp::specFromUrdfString(xml);
  ASSERT_EQ(spec.joints.size(), 2u);
  EXPECT_EQ(spec.joints[0].effort, 35.0);
  EXPECT_EQ(spec.joints[0].velocity, 2.5);
  EXPECT_TRUE(std::isinf(spec.joints[1].effort));
  EXPECT_TRUE(std::isinf(spec.joints[1].velocity));
  const DynChain chain(spec);
  EXPECT_EQ(chain.effortLimits()[0], 35.0);
  EXPECT_EQ(chain.velocityLimits()[0], 2.5);
  EXPECT_TRUE(std::isinf(chain.effortLimits()[1]));
  ChainSpec bad = spec;
  bad.joints[0].effort = -1.0;
  EXPECT_THROW(DynChain{bad}, gravcomp::ModelError);
  bad.joints[0].effort = std::nan("");
  EXPECT_THROW(DynChain{bad}, gravcomp::ModelError);
}
}  // namespace
