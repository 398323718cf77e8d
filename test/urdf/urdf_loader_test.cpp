// URDF loader (gravcomp::specFromUrdfString / specFromUrdfFile / loadUrdf): folding of fixed
// joints and side branches, joint types and axes, tip selection, and one-line errors on bad input.

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"

namespace {

using gravcomp::ChainSpec;
using gravcomp::JointSpec;
using gravcomp::UrdfError;
using DynChain = gravcomp::Chain<double, gravcomp::Dynamic>;

constexpr double kInf = std::numeric_limits<double>::infinity();

::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

template <typename A, typename B>
::testing::AssertionResult agreeRelative(const A& tau, const B& ref, double tolerance = 1e-9) {
  if (tau.size() != ref.size()) return ::testing::AssertionFailure() << "sizes differ";
  const double scale = std::max(1.0, ref.cwiseAbs().maxCoeff());
  const double error = (tau - ref).cwiseAbs().maxCoeff();
  if (error <= tolerance * scale) return ::testing::AssertionSuccess();
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", error);
  auto failure = ::testing::AssertionFailure() << "max error " << buffer << " (scale " << scale << ")\n tau =";
  for (Eigen::Index i = 0; i < tau.size(); ++i) failure << (std::snprintf(buffer, sizeof buffer, " %.17g", tau[i]), buffer);
  failure << "\n ref =";
  for (Eigen::Index i = 0; i < ref.size(); ++i) failure << (std::snprintf(buffer, sizeof buffer, " %.17g", ref[i]), buffer);
  return failure;
}

Eigen::Matrix3d rpy(double r, double p, double y) { return gravcomp::rotationFromRpy(r, p, y); }

// Torques of two chains over random poses and gravity vectors.
::testing::AssertionResult sameTorques(const DynChain& a, const DynChain& b, unsigned seed = 7) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes " << a.size() << " vs " << b.size();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-3.0, 3.0), unit(-1.0, 1.0);
  gravcomp::Workspace<double, gravcomp::Dynamic> wa(a), wb(b);
  Eigen::VectorXd q(a.size()), ta(a.size()), tb(b.size());
  for (int k = 0; k < 200; ++k) {
    for (int i = 0; i < a.size(); ++i) q[i] = angle(rng);
    const Eigen::Vector3d g = 15.0 * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
    if (gravcomp::compensation(a, wa, q, g, ta) != gravcomp::Status::Ok) return ::testing::AssertionFailure() << "status a";
    if (gravcomp::compensation(b, wb, q, g, tb) != gravcomp::Status::Ok) return ::testing::AssertionFailure() << "status b";
    auto result = agreeRelative(ta, tb);
    if (!result) return result << "\n at q = " << q.transpose() << ", g = " << g.transpose();
  }
  return ::testing::AssertionSuccess();
}

// --- small URDF writer ---------------------------------------------------------------------------
std::string num(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

std::string link(const std::string& name) { return "<link name=\"" + name + "\"/>\n"; }
std::string link(const std::string& name, double mass, const Eigen::Vector3d& com, const Eigen::Vector3d& diag,
                 const Eigen::Vector3d& inertial_rpy = Eigen::Vector3d::Zero()) {
  return "<link name=\"" + name + "\"><inertial><origin xyz=\"" + vec(com) + "\" rpy=\"" + vec(inertial_rpy) +
         "\"/><mass value=\"" + num(mass) + "\"/><inertia ixx=\"" + num(diag.x()) + "\" ixy=\"0\" ixz=\"0\" iyy=\"" +
         num(diag.y()) + "\" iyz=\"0\" izz=\"" + num(diag.z()) + "\"/></inertial></link>\n";
}
std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const Eigen::Vector3d& xyz = Eigen::Vector3d::Zero(), const Eigen::Vector3d& rpy_angles = Eigen::Vector3d::Zero(),
                  const std::string& axis = "0 0 1", const std::string& extra = "") {
  std::string out = "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
                    child + "\"/><origin xyz=\"" + vec(xyz) + "\" rpy=\"" + vec(rpy_angles) + "\"/>";
  if (type != "fixed") out += "<axis xyz=\"" + axis + "\"/>";
  if (type == "revolute" || type == "prismatic") out += "<limit lower=\"-2\" upper=\"2.5\" effort=\"10\" velocity=\"1\"/>";
  return out + extra + "</joint>\n";
}
std::string robot(const std::string& body) { return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "</robot>\n"; }

JointSpec jointSpec(const std::string& name, const std::string& link_name, const Eigen::Matrix3d& rotation,
                    const Eigen::Vector3d& position, double mass, const Eigen::Vector3d& com, const Eigen::Matrix3d& inertia,
                    gravcomp::JointType type = gravcomp::JointType::Revolute) {
  JointSpec j;
  j.name = name;
  j.link_name = link_name;
  j.type = type;
  j.rotation = rotation;
  j.position = position;
  j.link.mass = mass;
  j.link.com = com;
  j.link.inertia = inertia;
  j.lower = -2.0;
  j.upper = 2.5;
  return j;
}

void expectOneLine(const std::string& message) {
  EXPECT_FALSE(message.empty());
  EXPECT_EQ(message.find('\n'), std::string::npos) << "message has a newline: " << message;
  EXPECT_EQ(message.find('\r'), std::string::npos) << message;
}

// The UrdfError of parsing `xml` (fails the test when there is none).
std::string errorOf(const std::string& xml, const gravcomp::UrdfOptions& options = {}) {
  try {
    gravcomp::specFromUrdfString(xml, options, "test.urdf");
  } catch (const UrdfError& e) {
    expectOneLine(e.what());
    return e.what();
  } catch (const std::exception& e) {
    ADD_FAILURE() << "not a UrdfError: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << xml;
  return {};
}

class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() / ("gravcomp_urdf_test_" + std::to_string(rd()) + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string file = (path_ / name).string();
    std::ofstream(file) << text;
    return file;
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

// Hand-made combination of rigid parts (independent of the loader's code).
struct Part {
  double m;
  Eigen::Vector3d c;
  Eigen::Matrix3d I;  // about c, body axes
};
gravcomp::MassProperties combineByHand(const std::vector<Part>& parts) {
  gravcomp::MassProperties out;
  for (const Part& p : parts) out.mass += p.m;
  for (const Part& p : parts) out.com += p.m * p.c / out.mass;
  for (const Part& p : parts) {
    const Eigen::Vector3d d = p.c - out.com;
    Eigen::Matrix3d shift;
    shift << d.y() * d.y() + d.z() * d.z(), -d.x() * d.y(), -d.x() * d.z(),
             -d.x() * d.y(), d.x() * d.x() + d.z() * d.z(), -d.y() * d.z(),
             -d.x() * d.z(), -d.y() * d.z(), d.x() * d.x() + d.y() * d.y();
    out.inertia += p.I + p.m * shift;
  }
  return out;
}

// ================================================================================================
// Folding of fixed joints
// ================================================================================================

TEST(UrdfFold, FixedChildMassWithAxisAlignedNumbersByHand) {
  // link1: 1 kg at its origin, I = 0.1; a fixed child 1 m along x: 3 kg, I = 0.2.
  // Combined: 4 kg at x = 0.75; I = diag(0.3, 0.3 + 1*0.75^2 + 3*0.25^2, same) = diag(0.3, 1.05, 1.05).
  const std::string xml = robot(link("base") + joint("j1", "revolute", "base", "link1") +
                                link("link1", 1.0, {0, 0, 0}, {0.1, 0.1, 0.1}) +
                                joint("weld", "fixed", "link1", "block", {1, 0, 0}) +
                                link("block", 3.0, {0, 0, 0}, {0.2, 0.2, 0.2}));
  const ChainSpec spec = gravcomp::specFromUrdfString(xml);
  ASSERT_EQ(spec.joints.size(), 1u);
  EXPECT_NEAR(spec.joints[0].link.mass, 4.0, 1e-15);
  EXPECT_LT((spec.joints[0].link.com - Eigen::Vector3d(0.75, 0, 0)).norm(), 1e-15);
  Eigen::Matrix3d expected = Eigen::Vector3d(0.3, 1.05, 1.05).asDiagonal();
  EXPECT_LT((spec.joints[0].link.inertia - expected).cwiseAbs().maxCoeff(), 1e-14) << spec.joints[0].link.inertia;
  // The tip defaults to the end of the fixed line: the tool point is block's origin.
  EXPECT_LT((spec.tool_point - Eigen::Vector3d(1, 0, 0)).norm(), 1e-15);
  // Torque about z under gravity along -y: the combined first moment 4 kg * 0.75 m.
  const DynChain chain(spec);
  const Eigen::VectorXd tau = gravcomp::compensation(chain, Eigen::VectorXd::Zero(1), Eigen::Vector3d(0, -10, 0));
  EXPECT_NEAR(tau[0], 4.0 * 0.75 * 10.0, 1e-12);  // hold +30 N m against the load -30 N m about z
}

TEST(UrdfFold, FixedJointsBetweenMovableJointsMatchHandCombinedChain) {
  // base -j1-> l1 -fixed(xyz, rpy)-> l1b -fixed-> l1c -j2-> l2 -fixed-> tool
  const Eigen::Vector3d o1(0.1, -0.2, 0.3), r1(0.3, -0.5, 1.1);
  const Eigen::Vector3d of(0.25, 0.1, -0.4), rf(-0.7, 0.2, 0.4);
  const Eigen::Vector3d of2(-0.05, 0.3, 0.15), rf2(0.1, 1.2, -0.3);
  const Eigen::Vector3d o2(0.2, 0.0, 0.5), r2(1.0, 0.1, -0.2);
  const Eigen::Vector3d c1(0.05, 0.1, -0.02), c1b(-0.1, 0.2, 0.3), ri1b(0.4, -0.3, 0.9), c1c(0.3, -0.1, 0.05);
  const Eigen::Vector3d c2(0.01, -0.2, 0.4), ri2(-0.2, 0.6, 0.1);
  const Eigen::Vector3d d1(0.02, 0.03, 0.04), d1b(0.05, 0.06, 0.07), d1c(0.01, 0.012, 0.015), d2(0.2, 0.15, 0.1);
  const std::string xml = robot(
      link("base") + joint("j1", "revolute", "base", "l1", o1, r1, "1 0 0") + link("l1", 1.5, c1, d1) +
      joint("f1", "fixed", "l1", "l1b", of, rf) + link("l1b", 0.7, c1b, d1b, ri1b) +
      joint("f2", "fixed", "l1b", "l1c", of2, rf2) + link("l1c", 0.3, c1c, d1c) +
      joint("j2", "prismatic", "l1c", "l2", o2, r2, "0 1 0") + link("l2", 2.0, c2, d2, ri2) +
      joint("tool", "fixed", "l2", "tool_frame", {0.0, 0.0, 0.3}) + link("tool_frame"));
  const ChainSpec spec = gravcomp::specFromUrdfString(xml);
  ASSERT_EQ(spec.joints.size(), 2u);
  EXPECT_TRUE(spec.warnings.empty());

  // By hand: l1b in l1 at (of, R(rf)); l1c at (of + R(rf) of2, R(rf) R(rf2)); j2 from l1c.
  const Eigen::Matrix3d Rf = rpy(rf.x(), rf.y(), rf.z()), Rf2 = rpy(rf2.x(), rf2.y(), rf2.z());
  const Eigen::Matrix3d Ri1b = rpy(ri1b.x(), ri1b.y(), ri1b.z()), Ri2 = rpy(ri2.x(), ri2.y(), ri2.z());
  const Eigen::Matrix3d R1c = Rf * Rf2;
  const Eigen::Vector3d p1c = of + Rf * of2;
  const gravcomp::MassProperties body1 = combineByHand({
      {1.5, c1, d1.asDiagonal()},
      {0.7, of + Rf * c1b, Rf * Ri1b * d1b.asDiagonal() * Ri1b.transpose() * Rf.transpose()},
      {0.3, p1c + R1c * c1c, R1c * d1c.asDiagonal() * R1c.transpose()},
  });
  EXPECT_NEAR(spec.joints[0].link.mass, 2.5, 1e-14);
  EXPECT_LT((spec.joints[0].link.com - body1.com).norm(), 1e-14);
  EXPECT_LT((spec.joints[0].link.inertia - body1.inertia).cwiseAbs().maxCoeff(), 1e-14)
      << spec.joints[0].link.inertia << "\nvs\n" << body1.inertia;
  const Eigen::Matrix3d I2 = Ri2 * d2.asDiagonal() * Ri2.transpose();
  EXPECT_LT((spec.joints[1].link.inertia - I2).cwiseAbs().maxCoeff(), 1e-14);

  ChainSpec hand;
  hand.base_name = "base";
  hand.joints.push_back(jointSpec("j1", "l1", rpy(r1.x(), r1.y(), r1.z()), o1, body1.mass, body1.com, body1.inertia));
  hand.joints.back().axis = Eigen::Vector3d::UnitX();
  hand.joints.push_back(jointSpec("j2", "l2", R1c * rpy(r2.x(), r2.y(), r2.z()), p1c + R1c * o2, 2.0, c2, I2,
                                  gravcomp::JointType::Prismatic));
  hand.joints.back().axis = Eigen::Vector3d::UnitY();
  hand.tool_point = Eigen::Vector3d(0, 0, 0.3);
  EXPECT_LT((spec.joints[1].rotation - hand.joints[1].rotation).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((spec.joints[1].position - hand.joints[1].position).norm(), 1e-14);
  EXPECT_LT((spec.tool_point - hand.tool_point).norm(), 1e-15);
  EXPECT_TRUE(sameTorques(DynChain(spec), DynChain(hand)));
}

TEST(UrdfFold, FixedSideBranchSensorLinkIsFolded) {
  // link1 carries a sensor bracket and sensor on a fixed side branch, and the chain goes on via j2.
  const Eigen::Vector3d c1(0.1, 0.0, 0.2), cm(0.0, 0.02, 0.0), cs(0.01, 0.0, 0.0);
  const Eigen::Vector3d om(0.0, 0.15, 0.1), rm(0.0, 0.0, 1.5707963267948966), os(0.05, 0.0, 0.02), rs(0.3, 0.0, 0.0);
  const std::string body = link("base") + joint("j1", "revolute", "base", "link1", {0, 0, 0.1}) +
                           link("link1", 1.2, c1, {0.01, 0.01, 0.01}) +
                           joint("mount", "fixed", "link1", "bracket", om, rm) + link("bracket", 0.2, cm, {1e-4, 1e-4, 1e-4}) +
                           joint("sensor_joint", "fixed", "bracket", "sensor", os, rs) + link("sensor", 0.05, cs, {1e-5, 1e-5, 1e-5}) +
                           joint("j2", "revolute", "link1", "link2", {0.4, 0, 0}, {0.5, 0, 0}, "0 1 0") +
                           link("link2", 0.8, {0.2, 0, 0}, {0.005, 0.005, 0.005});
  const ChainSpec spec = gravcomp::specFromUrdfString(robot(body));
  ASSERT_EQ(spec.joints.size(), 2u);
  EXPECT_TRUE(spec.warnings.empty());
  EXPECT_LT(spec.tool_point.norm(), 1e-15);  // the default tip is link2, the only movable branch

  const Eigen::Matrix3d Rm = rpy(rm.x(), rm.y(), rm.z()), Rs = Rm * rpy(rs.x(), rs.y(), rs.z());
  const gravcomp::MassProperties body1 = combineByHand({
      {1.2, c1, 0.01 * Eigen::Matrix3d::Identity()},
      {0.2, om + Rm * cm, 1e-4 * Eigen::Matrix3d::Identity()},
      {0.05, om + Rm * os + Rs * cs, 1e-5 * Eigen::Matrix3d::Identity()},
  });
  EXPECT_NEAR(spec.joints[0].link.mass, 1.45, 1e-15);
  EXPECT_LT((spec.joints[0].link.com - body1.com).norm(), 1e-15);
  EXPECT_LT((spec.joints[0].link.inertia - body1.inertia).cwiseAbs().maxCoeff(), 1e-15);

  ChainSpec hand;
  hand.joints.push_back(jointSpec("j1", "link1", Eigen::Matrix3d::Identity(), {0, 0, 0.1}, body1.mass, body1.com, body1.inertia));
  hand.joints.push_back(jointSpec("j2", "link2", rpy(0.5, 0, 0), {0.4, 0, 0}, 0.8, {0.2, 0, 0}, 0.005 * Eigen::Matrix3d::Identity()));
  hand.joints.back().axis = Eigen::Vector3d::UnitY();
  EXPECT_TRUE(sameTorques(DynChain(spec), DynChain(hand)));

  // Without the sensor branch the torques change (the branch is not silently dropped).
  ChainSpec bare = hand;
  bare.joints[0].link.mass = 1.2;
  bare.joints[0].link.com = c1;
  EXPECT_FALSE(sameTorques(DynChain(spec), DynChain(bare)));
}

TEST(UrdfFold, MasslessLinksHaveZeroMass) {
  // No <inertial> anywhere on link1 and on a fixed frame under it; link2 has the only mass.
  const std::string xml = robot(link("base") + joint("j1", "revolute", "base", "link1") + link("link1") +
                                joint("frame", "fixed", "link1", "marker", {0.3, 0, 0}) + link("marker") +
                                joint("j2", "revolute", "link1", "link2", {0.5, 0, 0}, {1.5707963267948966, 0, 0}) +
                                link("link2", 2.0, {0.25, 0, 0}, {0.01, 0.02, 0.02}) +
                                joint("j3", "revolute", "link2", "link3", {0.5, 0, 0}) + link("link3"));
  const ChainSpec spec = gravcomp::specFromUrdfString(xml);
  ASSERT_EQ(spec.joints.size(), 3u);
  EXPECT_EQ(spec.joints[0].link.mass, 0.0);
  EXPECT_EQ(spec.joints[0].link.inertia, Eigen::Matrix3d::Zero());
  EXPECT_EQ(spec.joints[2].link.mass, 0.0);
  const DynChain chain(spec);
  // Level gravity along -z; joint 1 about z sees nothing; the tip joint 3 carries no mass.
  const Eigen::VectorXd q = Eigen::Vector3d(0.3, 0.4, -0.2);
  const Eigen::VectorXd tau = gravcomp::compensation(chain, q, Eigen::Vector3d(0, 0, -9.81));
  EXPECT_NEAR(tau[2], 0.0, 1e-15);
  // Joint 2 by hand: link2's frame is Rz(q1) Rx(pi/2) Rz(q2) in the base; h = 2 kg * (0.25, 0, 0) in
  // it; the hold torque is -z . (h x g) with g expressed in link2's frame.
  const Eigen::Matrix3d r_base_link2 = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                       rpy(1.5707963267948966, 0, 0) *
                                       Eigen::AngleAxisd(q[1], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d g2 = r_base_link2.transpose() * Eigen::Vector3d(0, 0, -9.81);
  const Eigen::Vector3d h2(2.0 * 0.25, 0, 0);
  EXPECT_NEAR(tau[1], -h2.cross(g2).z(), 1e-12);
  EXPECT_GT(std::abs(tau[1]), 0.1);
}

// ================================================================================================
// Joint types and axes
// ================================================================================================

TEST(UrdfJoints, ContinuousIsRevoluteWithoutLimits) {
  const std::string xml = robot(link("base") + joint("spin", "continuous", "base", "wheel", {0, 0, 0}, {0, 0, 0}, "0 1 0") +
                                link("wheel", 1.0, {0.1, 0, 0}, {0.01, 0.01, 0.01}) +
                                joint("spin2", "continuous", "wheel", "wheel2", {0.2, 0, 0}, {0, 0, 0}, "1 0 0",
                                      "<limit effort=\"3\" velocity=\"2\"/>") +
                                link("wheel2", 1.0, {0, 0.1, 0}, {0.01, 0.01, 0.01}));
  const ChainSpec spec = gravcomp::specFromUrdfString(xml);
  ASSERT_EQ(spec.joints.size(), 2u);
  for (const JointSpec& j : spec.joints) {
    EXPECT_EQ(j.type, gravcomp::JointType::Revolute) << j.name;
    EXPECT_EQ(j.lower, -kInf) << j.name;
    EXPECT_EQ(j.upper, kInf) << j.name;
  }
  const DynChain chain(spec);
  EXPECT_EQ(chain.lowerLimits()[0], -kInf);
  EXPECT_EQ(chain.upperLimits()[1], kInf);
  // The same chain written with revolute joints: the same torques.
  std::string revolute = xml;
  revolute = std::regex_replace(revolute, std::regex("continuous"), "revolute");
  revolute = std::regex_replace(revolute, std::regex("<limit effort=\"3\" velocity=\"2\"/>"), "");
  revolute = std::regex_replace(revolute, std::regex("<axis xyz=\"([^\"]*)\"/>"),
                                "<axis xyz=\"$1\"/><limit lower=\"-4\" upper=\"4\" effort=\"1\" velocity=\"1\"/>");
  const ChainSpec as_revolute = gravcomp::specFromUrdfString(revolute);
  EXPECT_EQ(as_revolute.joints[0].lower, -4.0);
  EXPECT_TRUE(sameTorques(chain, DynChain(as_revolute)));
}

TEST(UrdfJoints, RevoluteAndPrismaticLimitsAreRead) {
  const std::string xml = robot(link("base") + joint("a", "revolute", "base", "l1") + link("l1", 1.0, {0.1, 0, 0}, {0.01, 0.01, 0.01}) +
                                joint("b", "prismatic", "l1", "l2", {0, 0, 0}, {0, 0, 0}, "1 0 0") +
                                link("l2", 1.0, {0.1, 0, 0}, {0.01, 0.01, 0.01}));
  const DynChain chain(gravcomp::specFromUrdfString(xml));
  EXPECT_EQ(chain.jointType(0), gravcomp::JointType::Revolute);
  EXPECT_EQ(chain.jointType(1), gravcomp::JointType::Prismatic);
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(chain.lowerLimits()[i], -2.0);
    EXPECT_EQ(chain.upperLimits()[i], 2.5);
  }
  EXPECT_EQ(chain.jointNames(), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(chain.linkNames(), (std::vector<std::string>{"l1", "l2"}));
  EXPECT_EQ(chain.baseName(), "base");
}

TEST(UrdfJoints, NonNormalizedAxesEqualUnitAxes) {
  // Revolute and prismatic joints with scaled axes give the same torques as their unit axes.
  auto make = [](const std::string& a1, const std::string& a2, const std::string& a3) {
    return robot(link("base") + joint("j1", "revolute", "base", "l1", {0.1, 0.2, 0}, {0.2, 0.3, 0.4}, a1) +
                 link("l1", 1.0, {0.1, 0.2, 0.3}, {0.01, 0.01, 0.01}) +
                 joint("j2", "prismatic", "l1", "l2", {0.3, 0, 0}, {-0.5, 0, 0.9}, a2) +
                 link("l2", 0.5, {0.0, 0.1, 0.2}, {0.01, 0.01, 0.01}) +
                 joint("j3", "revolute", "l2", "l3", {0, 0, 0.4}, {0, 0.7, 0}, a3) +
                 link("l3", 0.7, {0.3, 0.0, 0.1}, {0.01, 0.01, 0.01}));
  };
  const DynChain unit(gravcomp::specFromUrdfString(make("0 0 1", "0 1 0", "0.6 0 0.8")));
  const DynChain scaled(gravcomp::specFromUrdfString(make("0 0 2", "0 3 0", "3 0 4")));
  const DynChain tiny(gravcomp::specFromUrdfString(make("0 0 0.001", "0 0.25 0", "0.006 0 0.008")));
  EXPECT_TRUE(sameTorques(scaled, unit));
  EXPECT_TRUE(sameTorques(tiny, unit));
  // The spec holds unit axes.
  const ChainSpec spec = gravcomp::specFromUrdfString(make("0 0 2", "0 3 0", "3 0 4"));
  EXPECT_LT((spec.joints[2].axis - Eigen::Vector3d(0.6, 0, 0.8)).norm(), 1e-15);
  // A prismatic q is metres along the unit axis: the tool moves 1:1.
  gravcomp::Workspace<double, gravcomp::Dynamic> ws_u(unit), ws_s(scaled);
  const Eigen::VectorXd q = Eigen::Vector3d(0.2, 0.35, -0.4);
  EXPECT_EQ(gravcomp::forwardKinematics(unit, ws_u, q), gravcomp::Status::Ok);
  EXPECT_EQ(gravcomp::forwardKinematics(scaled, ws_s, q), gravcomp::Status::Ok);
  EXPECT_LT((gravcomp::toolPosition(unit, ws_u) - gravcomp::toolPosition(scaled, ws_s)).norm(), 1e-14);
}

// ================================================================================================
// Trees and tips
// ================================================================================================

std::string twoBranchTree(const std::string& right_type = "revolute") {
  // base -> torso (revolute) -> left_arm (revolute) -> left_hand (fixed)
  //                          -> right_arm (right_type) -> right_hand (fixed)
  return robot(link("base") + joint("waist", "revolute", "base", "torso", {0, 0, 0.2}) +
               link("torso", 5.0, {0, 0, 0.3}, {0.1, 0.1, 0.05}) +
               joint("left_shoulder", "revolute", "torso", "left_arm", {0, 0.2, 0.5}, {0, 0, 0}, "0 1 0") +
               link("left_arm", 1.0, {0.2, 0, 0}, {0.01, 0.02, 0.02}) +
               joint("left_wrist", "fixed", "left_arm", "left_hand", {0.4, 0, 0}) + link("left_hand", 0.3, {0.05, 0, 0}, {1e-3, 1e-3, 1e-3}) +
               joint("right_shoulder", right_type, "torso", "right_arm", {0, -0.2, 0.5}, {0.3, 0, 0}, "0 1 0") +
               link("right_arm", 1.5, {0.25, 0, 0}, {0.01, 0.02, 0.02}) +
               joint("right_wrist", "fixed", "right_arm", "right_hand", {0.4, 0, 0}) + link("right_hand", 0.4, {0.05, 0, 0}, {1e-3, 1e-3, 1e-3}));
}

TEST(UrdfTree, TwoMovableBranchesWithoutTipListsBothLeaves) {
  const std::string message = errorOf(twoBranchTree());
  EXPECT_TRUE(contains(message, "left_hand"));
  EXPECT_TRUE(contains(message, "right_hand"));
  EXPECT_TRUE(contains(message, "test.urdf"));
  EXPECT_TRUE(contains(message, "tip"));
}

TEST(UrdfTree, TipSelectsRootToTipChainAndWarnsAboutOffChainJoint) {
  gravcomp::UrdfOptions options;
  options.tip = "left_hand";
  const ChainSpec spec = gravcomp::specFromUrdfString(twoBranchTree(), options);
  ASSERT_EQ(spec.joints.size(), 2u);
  EXPECT_EQ(spec.joints[0].name, "waist");
  EXPECT_EQ(spec.joints[1].name, "left_shoulder");
  EXPECT_LT((spec.tool_point - Eigen::Vector3d(0.4, 0, 0)).norm(), 1e-15);
  ASSERT_EQ(spec.warnings.size(), 1u);
  EXPECT_TRUE(contains(spec.warnings[0], "right_shoulder"));
  for (const std::string& w : spec.warnings) expectOneLine(w);

  // The off-chain branch is folded at position 0: the same as that joint welded (fixed).
  std::string welded = twoBranchTree("fixed");
  const ChainSpec spec_welded = gravcomp::specFromUrdfString(welded, options);
  EXPECT_TRUE(spec_welded.warnings.empty());
  EXPECT_NEAR(spec.joints[0].link.mass, 5.0, 1e-14);  // the torso; the right arm is a folded body on it
  ASSERT_EQ(spec.folded.size(), 1u);
  EXPECT_EQ(spec.folded[0].name, "right_shoulder");
  EXPECT_NEAR(DynChain(spec).mass(0), 5.0 + 1.5 + 0.4, 1e-14);
  EXPECT_NEAR(spec_welded.joints[0].link.mass, 5.0 + 1.5 + 0.4, 1e-14);
  EXPECT_TRUE(sameTorques(DynChain(spec), DynChain(spec_welded)));

  // The other tip gives the other chain, warning about the left shoulder.
  options.tip = "right_arm";
  const ChainSpec right = gravcomp::specFromUrdfString(twoBranchTree(), options);
  ASSERT_EQ(right.joints.size(), 2u);
  EXPECT_EQ(right.joints[1].name, "right_shoulder");
  ASSERT_EQ(right.warnings.size(), 1u);
  EXPECT_TRUE(contains(right.warnings[0], "left_shoulder"));
  // right_hand hangs off the tip by a fixed joint: folded into right_arm, even though it is past the tip.
  EXPECT_NEAR(right.joints[1].link.mass, 1.9, 1e-14);
  EXPECT_LT(right.tool_point.norm(), 1e-15);
}

TEST(UrdfTree, TipInsideTheChainStopsThere) {
  gravcomp::UrdfOptions options;
  options.tip = "torso";
  const ChainSpec spec = gravcomp::specFromUrdfString(twoBranchTree(), options);
  ASSERT_EQ(spec.joints.size(), 1u);
  EXPECT_EQ(spec.warnings.size(), 2u);  // both shoulders are off the chain now
  EXPECT_EQ(spec.folded.size(), 2u);
  EXPECT_NEAR(DynChain(spec).mass(0), 5.0 + 1.3 + 1.9, 1e-14);
}

TEST(UrdfTree, UnknownTipIsNamed) {
  gravcomp::UrdfOptions options;
  options.tip = "no_such_link";
  const std::string message = errorOf(twoBranchTree(), options);
  EXPECT_TRUE(contains(message, "no_such_link"));
}

TEST(UrdfTree, TipAtTheRootIsAnError) {
  gravcomp::UrdfOptions options;
  options.tip = "base";
  const std::string message = errorOf(twoBranchTree(), options);
  EXPECT_TRUE(contains(message, "movable"));
}

TEST(UrdfTree, FixedCountMismatchNamesBothCounts) {
  TempDir dir;
  const std::string path = dir.write("two_joint.urdf", robot(link("base") + joint("j1", "revolute", "base", "l1") +
                                                             link("l1", 1.0, {0.1, 0, 0}, {0.01, 0.01, 0.01}) +
                                                             joint("j2", "revolute", "l1", "l2", {0.2, 0, 0}) +
                                                             link("l2", 1.0, {0.1, 0, 0}, {0.01, 0.01, 0.01})));
  try {
    gravcomp::loadUrdf<double, 3>(path);
    ADD_FAILURE() << "no error";
  } catch (const UrdfError& e) {
    std::string message = e.what();
    expectOneLine(message);
    EXPECT_TRUE(contains(message, path));
    message.replace(message.find(path), path.size(), "");  // the temp path may hold digits
    EXPECT_TRUE(std::regex_search(message, std::regex("\\b2\\b"))) << message;
    EXPECT_TRUE(std::regex_search(message, std::regex("\\b3\\b"))) << message;
  }
  EXPECT_EQ((gravcomp::loadUrdf<double, 2>(path).size()), 2);
  EXPECT_EQ((gravcomp::loadUrdf<double, gravcomp::Dynamic>(path).size()), 2);
}

// ================================================================================================
// Bad input: one-line UrdfError each
// ================================================================================================

const std::string kGoodLink = "<link name=\"l1\"><inertial><mass value=\"1\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" "
                              "iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/></inertial></link>\n";

TEST(UrdfErrors, MalformedXml) {
  const std::string message = errorOf("<robot name=\"x\"><link name=\"base\"></robot");
  EXPECT_TRUE(contains(message, "test.urdf"));
}

TEST(UrdfErrors, NotARobot) {
  errorOf("<?xml version=\"1.0\"?><sdf version=\"1.6\"/>");
  errorOf("just some text");
}

TEST(UrdfErrors, MissingFile) {
  TempDir dir;
  const std::string path = dir.file("does_not_exist.urdf");
  try {
    gravcomp::specFromUrdfFile(path);
    ADD_FAILURE() << "no error";
  } catch (const UrdfError& e) {
    expectOneLine(e.what());
    EXPECT_TRUE(contains(e.what(), path));
  }
}

TEST(UrdfErrors, EmptyFile) {
  TempDir dir;
  const std::string path = dir.write("empty.urdf", "");
  try {
    gravcomp::specFromUrdfFile(path);
    ADD_FAILURE() << "no error";
  } catch (const UrdfError& e) {
    expectOneLine(e.what());
    EXPECT_TRUE(contains(e.what(), path));
    EXPECT_TRUE(contains(e.what(), "empty"));
  }
}

TEST(UrdfErrors, MalformedFileNamesThePath) {
  TempDir dir;
  const std::string path = dir.write("broken.urdf", "<robot name=\"x\"><link name=\"a\"/><joint");
  try {
    gravcomp::specFromUrdfFile(path);
    ADD_FAILURE() << "no error";
  } catch (const UrdfError& e) {
    expectOneLine(e.what());
    EXPECT_TRUE(contains(e.what(), path));
  }
}

TEST(UrdfErrors, NegativeMassNamesTheLink) {
  const std::string xml = robot(link("base") + joint("j1", "revolute", "base", "heavy_link") +
                                link("heavy_link", -1.0, {0, 0, 0}, {0.01, 0.01, 0.01}));
  const std::string message = errorOf(xml);
  EXPECT_TRUE(contains(message, "heavy_link"));
  EXPECT_TRUE(contains(message, "negative"));
}

TEST(UrdfErrors, NegativeMassOnAFoldedLinkNamesThatLink) {
  const std::string xml = robot(link("base") + joint("j1", "revolute", "base", "l1") + kGoodLink +
                                joint("weld", "fixed", "l1", "bad_bracket", {0.1, 0, 0}) +
                                link("bad_bracket", -0.5, {0, 0, 0}, {0.01, 0.01, 0.01}));
  EXPECT_TRUE(contains(errorOf(xml), "bad_bracket"));
}

TEST(UrdfErrors, StrictInertiaBreakingTriangleInequalityNamesTheLink) {
  // Principal moments 0.01, 0.01, 0.05: 0.01 + 0.01 < 0.05.
  const std::string xml = robot(link("base") + joint("j1", "revolute", "base", "odd_link") +
                                link("odd_link", 1.0, {0, 0, 0}, {0.01, 0.01, 0.05}));
  gravcomp::UrdfOptions strict;
  strict.strict = true;
  const std::string message = errorOf(xml, strict);
  EXPECT_TRUE(contains(message, "odd_link"));
  EXPECT_TRUE(contains(message, "triangle"));
}

TEST(UrdfErrors, StrictNegativeDefiniteInertiaNamesTheLink) {
  const std::string xml = robot(link("base") + joint("j1", "revolute", "base", "neg_link") +
                                link("neg_link", 1.0, {0, 0, 0}, {-0.01, 0.01, 0.01}));
  gravcomp::UrdfOptions strict;
  strict.strict = true;
  EXPECT_TRUE(contains(errorOf(xml, strict), "neg_link"));
}

TEST(UrdfErrors, FloatingJoint) {
  const std::string xml = robot(link("base") + "<joint name=\"free\" type=\"floating\"><parent link=\"base\"/><child link=\"l1\"/></joint>" +
                                kGoodLink);
  const std::string message = errorOf(xml);
  EXPECT_TRUE(contains(message, "free"));
  EXPECT_TRUE(contains(message, "floating"));
}

TEST(UrdfErrors, PlanarJoint) {
  const std::string xml = robot(link("base") + "<joint name=\"slide\" type=\"planar\"><parent link=\"base\"/><child link=\"l1\"/>"
                                "<axis xyz=\"0 0 1\"/></joint>" + kGoodLink);
  const std::string message = errorOf(xml);
  EXPECT_TRUE(contains(message, "slide"));
  EXPECT_TRUE(contains(message, "planar"));
}

TEST(UrdfErrors, ZeroAxis) {
  for (const std::string type : {"revolute", "prismatic", "continuous"}) {
    const std::string xml = robot(link("base") + joint("j_zero", type, "base", "l1", {0, 0, 0}, {0, 0, 0}, "0 0 0") + kGoodLink);
    const std::string message = errorOf(xml);
    EXPECT_TRUE(contains(message, "j_zero")) << type;
    EXPECT_TRUE(contains(message, "axis")) << type;
  }
}

TEST(UrdfErrors, MimicJointOnTheChain) {
  const std::string xml = robot(link("base") + joint("j1", "revolute", "base", "l1") + kGoodLink +
                                joint("follower", "revolute", "l1", "l2", {0.1, 0, 0}, {0, 0, 0}, "0 0 1",
                                      "<mimic joint=\"j1\" multiplier=\"2\" offset=\"0\"/>") +
                                link("l2", 1.0, {0.1, 0, 0}, {0.01, 0.01, 0.01}));
  const std::string message = errorOf(xml);
  EXPECT_TRUE(contains(message, "follower"));
  EXPECT_TRUE(contains(message, "mimic"));
}

TEST(UrdfErrors, NoMovableJoints) {
  const std::string message = errorOf(robot(link("base") + joint("weld", "fixed", "base", "l1") + kGoodLink));
  EXPECT_TRUE(contains(message, "movable"));
  errorOf(robot(link("lonely")));
}

// urdfdom 3.0 logs "Could not parse inertial element" for an unparsable mass or inertia (or a
// missing <mass>) but still returns a model, with zeros in that link's inertial. The loader turns
// the logged error into a UrdfError instead of loading mass 0.
TEST(UrdfErrors, UnparsableMassOrInertiaIsAnError) {
  for (const std::string inertial : {
           "<mass value=\"1,5\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>",
           "<mass value=\"inf\"/><inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>",
           "<mass value=\"2\"/><inertia ixx=\"nan\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>",
           "<inertia ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"/>",
       }) {
    const std::string xml = robot(link("base") + joint("j1", "continuous", "base", "arm") + "<link name=\"arm\"><inertial>" +
                                  "<origin xyz=\"0.3 0 0\"/>" + inertial + "</inertial></link>\n");
    EXPECT_TRUE(contains(errorOf(xml), "arm")) << inertial;
  }
}

TEST(UrdfErrors, UrdfdomPrintsNothing) {
  // urdfdom reports through console_bridge; the loader must keep it off the console.
  const std::vector<std::string> bad = {
      "<robot name=\"x\"><link name=\"base\"></robot",
      "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint><link name=\"b\"/></robot>",
      "<robot name=\"x\"><link name=\"a\"/><joint name=\"j\" type=\"wobbly\"><parent link=\"a\"/><child link=\"b\"/></joint><link name=\"b\"/></robot>",
      "<robot name=\"x\"><link name=\"a\"/><link name=\"a\"/></robot>",
      "<robot name=\"x\"><link name=\"a\"><inertial><mass value=\"heavy\"/></inertial></link></robot>",
      "",
  };
  for (const std::string& xml : bad) {
    testing::internal::CaptureStderr();
    testing::internal::CaptureStdout();
    bool threw = false;
    try {
      gravcomp::specFromUrdfString(xml, {}, "quiet.urdf");
    } catch (const UrdfError& e) {
      threw = true;
      expectOneLine(e.what());
    }
    const std::string err = testing::internal::GetCapturedStderr();
    const std::string out = testing::internal::GetCapturedStdout();
    EXPECT_TRUE(threw) << xml;
    EXPECT_EQ(err, "") << "for: " << xml;
    EXPECT_EQ(out, "") << "for: " << xml;
  }
  // A good file prints nothing either.
  testing::internal::CaptureStderr();
  EXPECT_EQ(gravcomp::specFromUrdfFile(std::string(GRAVCOMP_SOURCE_DIR) + "/urdf/raven_right.urdf").joints.size(), 3u);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(UrdfErrors, ParseErrorCarriesUrdfdomReason) {
  // A revolute joint without <limit>: urdfdom's own reason should reach the message.
  const std::string xml = "<robot name=\"x\"><link name=\"a\"/><joint name=\"needs_limits\" type=\"revolute\"><parent link=\"a\"/>"
                          "<child link=\"b\"/><axis xyz=\"0 0 1\"/></joint><link name=\"b\"/></robot>";
  const std::string message = errorOf(xml);
  EXPECT_TRUE(contains(message, "needs_limits"));
}

}  // namespace
