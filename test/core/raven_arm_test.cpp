// The built-in RAVEN II arms against a hand transcription of the thesis's Tables 2.1-2.3 (docs/design.md §3):
// modified DH T = RotX(alpha) TransX(a) RotZ(theta) TransZ(d), the software's joint offsets, the base
// rotation R_0B, and the thesis's O(N^2) gravity torques, over a grid across the joint limits and
// base tilts. Nothing here goes through specFromModifiedDH() or the library's kinematics.

#include <cmath>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "torque_compare.hpp"

namespace {

namespace raven = gravcomp::raven;
using raven::Arm;

constexpr double kPi = 3.14159265358979323846;
constexpr double deg(double d) { return d * kPi / 180.0; }

Eigen::Matrix4d rotX(double a) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(1, 1) = std::cos(a);
  t(1, 2) = -std::sin(a);
  t(2, 1) = std::sin(a);
  t(2, 2) = std::cos(a);
  return t;
}
Eigen::Matrix4d rotZ(double a) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(0, 0) = std::cos(a);
  t(0, 1) = -std::sin(a);
  t(1, 0) = std::sin(a);
  t(1, 1) = std::cos(a);
  return t;
}
Eigen::Matrix4d trans(double x, double y, double z) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(0, 3) = x;
  t(1, 3) = y;
  t(2, 3) = z;
  return t;
}
Eigen::Matrix4d dh(double alpha, double a, double theta, double d) {
  return rotX(alpha) * trans(a, 0, 0) * rotZ(theta) * trans(0, 0, d);
}

struct HandModel {
  Eigen::Matrix4d t01, t12, t23;
  Eigen::Vector3d com[3];
  double mass[3] = {0.494, 0.750, 0.231};
  Eigen::Matrix3d r_0b;
};

enum class Coms { Thesis, Software, ThesisLiteral };

// Tables 2.1 / 2.2 with docs/design.md §3's joint offsets; Table 2.3 (or the software's) COMs.
HandModel handModel(Arm arm, const Eigen::Vector3d& j, Coms coms = Coms::Thesis) {
  const double la12 = deg(75), la23 = deg(52);
  HandModel m;
  // The software's R (g_0 = R v, v in a z-down frame), and our B (z up) = that frame turned by
  // pi about x: R_0B = R diag(1, -1, -1).
  Eigen::Matrix3d r;
  if (arm == Arm::Left) {
    m.t01 = dh(0, 0, j[0] + deg(205), 0);
    m.t12 = dh(la12, 0, j[1] + deg(180), 0);
    m.t23 = dh(kPi - la23, 0, kPi / 2, j[2]);
    m.com[0] = Eigen::Vector3d(0.007, 0.097, -0.138);
    m.com[1] = Eigen::Vector3d(-0.002, -0.183, -0.231);
    if (coms == Coms::Software) {
      m.com[0] = Eigen::Vector3d(0.0065, 0.09775, -0.13771);
      m.com[1] = Eigen::Vector3d(-0.002, -0.18274, -0.23053);
    }
    r << 0, 0, -1, 1, 0, 0, 0, -1, 0;
  } else {
    m.t01 = dh(kPi, 0, j[0] + deg(25), 0);
    m.t12 = dh(la12, 0, j[1], 0);
    m.t23 = dh(la23, 0, -kPi / 2, j[2]);
    m.com[0] = Eigen::Vector3d(-0.007, -0.097, 0.138);
    m.com[1] = Eigen::Vector3d(coms == Coms::ThesisLiteral ? 0.002 : -0.002, -0.183, 0.231);  // printed +0.002; mirrored -0.002
    if (coms == Coms::Software) {
      m.com[0] = Eigen::Vector3d(-0.0065, -0.09775, 0.13771);
      m.com[1] = Eigen::Vector3d(-0.002, -0.18274, 0.23053);
    }
    r << 0, 0, -1, -1, 0, 0, 0, 1, 0;
  }
  m.com[2] = Eigen::Vector3d::Zero();
  m.r_0b = r * Eigen::Vector3d(1, -1, -1).asDiagonal();
  return m;
}

Eigen::Vector3d point(const Eigen::Matrix4d& t, const Eigen::Vector3d& p) {
  return t.topLeftCorner<3, 3>() * p + t.topRightCorner<3, 1>();
}

// The thesis §2.1 in DH frames: tau_i = z . sum_{j>=i} m_j (iC_j x ig), prismatic M_i (ig)_z; G = -tau.
Eigen::Vector3d handCompensation(const HandModel& m, const Eigen::Vector3d& g_base) {
  const Eigen::Matrix4d t0[3] = {m.t01, m.t01 * m.t12, m.t01 * m.t12 * m.t23};
  const Eigen::Vector3d g0 = m.r_0b * g_base;
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Matrix4d inverse = t0[i].inverse();
    const Eigen::Vector3d gi = t0[i].topLeftCorner<3, 3>().transpose() * g0;
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
    double mass = 0;
    for (int k = i; k < 3; ++k) {
      moment += m.mass[k] * point(inverse, point(t0[k], m.com[k]));
      mass += m.mass[k];
    }
    out[i] = i < 2 ? -moment.cross(gi).z() : -mass * gi.z();
  }
  return out;
}

Eigen::Vector3d handTool(const HandModel& m) {
  return m.r_0b.transpose() * point(m.t01 * m.t12 * m.t23, Eigen::Vector3d(0, 0, -0.47));
}

Eigen::Matrix3d tiltX(double a) { return rotX(a).topLeftCorner<3, 3>(); }
Eigen::Matrix3d tiltY(double a) {
  Eigen::Matrix3d r;
  r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
  return r;
}

const char* name(Arm arm) { return arm == Arm::Left ? "left" : "right"; }

void gridAgainstHand(Arm arm, raven::ComSource source, Coms coms) {
  const gravcomp::Chain<double, 3> chain = raven::chain(arm, source);
  gravcomp::Workspace<double, 3> ws(chain);
  int cases = 0;
  for (double j1 = 0; j1 <= 90.01; j1 += 22.5)
    for (double j2 = 45; j2 <= 135.01; j2 += 22.5)
      for (double d3 : {0.23, 0.31, 0.40, 0.48, 0.56})
        for (double tilt_x : {-25.0, -10.0, 0.0, 10.0, 25.0})
          for (double tilt_y : {-25.0, 0.0, 12.5, 25.0}) {
            const Eigen::Vector3d j(deg(j1), deg(j2), d3);
            // A base tilted by R_WB at rest: apparent gravity in B is R_WB^T (0, 0, -9.81).
            const Eigen::Vector3d g = (tiltX(deg(tilt_x)) * tiltY(deg(tilt_y))).transpose() * Eigen::Vector3d(0, 0, -9.81);
            Eigen::Vector3d tau;
            ASSERT_EQ(gravcomp::compensation(chain, ws, j, g, tau), gravcomp::Status::Ok);
            EXPECT_TRUE(gravcomp_test::torquesAgree(tau, handCompensation(handModel(arm, j, coms), g), 1e-12))
                << name(arm) << " arm, J = " << j1 << " deg, " << j2 << " deg, " << d3 << " m, tilt " << tilt_x
                << " / " << tilt_y << " deg";
            ++cases;
          }
  EXPECT_EQ(cases, 5 * 5 * 5 * 5 * 4);
}

TEST(RavenArm, LeftGravityMatchesHandTranscription) { gridAgainstHand(Arm::Left, raven::ComSource::Thesis, Coms::Thesis); }
TEST(RavenArm, RightGravityMatchesHandTranscription) { gridAgainstHand(Arm::Right, raven::ComSource::Thesis, Coms::Thesis); }
TEST(RavenArm, SoftwareComsLeft) { gridAgainstHand(Arm::Left, raven::ComSource::Software, Coms::Software); }
TEST(RavenArm, SoftwareComsRight) { gridAgainstHand(Arm::Right, raven::ComSource::Software, Coms::Software); }
TEST(RavenArm, ThesisLiteralComsRight) { gridAgainstHand(Arm::Right, raven::ComSource::ThesisLiteral, Coms::ThesisLiteral); }

TEST(RavenArm, HomeUnderLevelGravity) {
  EXPECT_TRUE(gravcomp_test::matricesAgree(raven::home(), Eigen::Vector3d(deg(30), deg(90), 0.40), 1e-15));
  for (Arm arm : {Arm::Left, Arm::Right}) {
    SCOPED_TRACE(name(arm));
    const gravcomp::Chain<double, 3> chain = raven::chain(arm);
    const Eigen::Vector3d g(0, 0, -9.81);
    const Eigen::Vector3d tau = gravcomp::compensation(chain, raven::home(), g);
    EXPECT_TRUE(gravcomp_test::torquesAgree(tau, handCompensation(handModel(arm, raven::home()), g), 1e-12));
  }
}

TEST(RavenArm, FramesAndToolMatchHandTranscription) {
  for (Arm arm : {Arm::Left, Arm::Right}) {
    const gravcomp::Chain<double, 3> chain = raven::chain(arm);
    gravcomp::Workspace<double, 3> ws(chain);
    for (double j1 : {0.0, 30.0, 90.0})
      for (double j2 : {45.0, 90.0, 135.0})
        for (double d3 : {0.23, 0.40, 0.56}) {
          SCOPED_TRACE(::testing::Message() << name(arm) << " arm, J = " << j1 << ", " << j2 << ", " << d3);
          const Eigen::Vector3d j(deg(j1), deg(j2), d3);
          const HandModel m = handModel(arm, j);
          ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, j), gravcomp::Status::Ok);
          Eigen::Matrix4d base_from_0 = Eigen::Matrix4d::Identity();
          base_from_0.topLeftCorner<3, 3>() = m.r_0b.transpose();
          const Eigen::Matrix4d frames[3] = {base_from_0 * m.t01, base_from_0 * m.t01 * m.t12,
                                             base_from_0 * m.t01 * m.t12 * m.t23};
          for (int i = 0; i < 3; ++i)
            EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::linkPose(chain, ws, i).matrix(), frames[i], 1e-12)) << i;
          EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::toolPosition(chain, ws), handTool(m), 1e-12));
          // Frames 0, 1 and 2 share their origin at the RCM, the base origin.
          EXPECT_LT(gravcomp::linkPose(chain, ws, 1).translation().norm(), 1e-15);
          // The tool tip is |d3 + d4| from the RCM along the insertion axis.
          EXPECT_NEAR(gravcomp::toolPosition(chain, ws).norm(), std::abs(d3 - 0.47), 1e-12);
        }
  }
}

TEST(RavenArm, BaseRotationAndLevelGravity) {
  for (Arm arm : {Arm::Left, Arm::Right}) {
    SCOPED_TRACE(name(arm));
    const Eigen::Matrix3d r_0b = raven::rotationFrame0FromBase(arm);
    EXPECT_TRUE(gravcomp_test::matricesAgree(r_0b, handModel(arm, raven::home()).r_0b, 0.0));
    EXPECT_NEAR(r_0b.determinant(), 1.0, 1e-15);
    EXPECT_TRUE(gravcomp_test::matricesAgree(r_0b * r_0b.transpose(), Eigen::Matrix3d::Identity(), 1e-15));
    // Level: g_0 = (-9.81, 0, 0), frame 0's x points up.
    EXPECT_TRUE(gravcomp_test::matricesAgree(r_0b * Eigen::Vector3d(0, 0, -9.81), Eigen::Vector3d(-9.81, 0, 0), 1e-15));
  }
}

TEST(RavenArm, JointsAndLimits) {
  for (Arm arm : {Arm::Left, Arm::Right}) {
    SCOPED_TRACE(name(arm));
    const gravcomp::Chain<double, 3> chain = raven::chain(arm);
    EXPECT_EQ(chain.jointType(0), gravcomp::JointType::Revolute);
    EXPECT_EQ(chain.jointType(1), gravcomp::JointType::Revolute);
    EXPECT_EQ(chain.jointType(2), gravcomp::JointType::Prismatic);
    EXPECT_TRUE(gravcomp_test::matricesAgree(chain.lowerLimits(), Eigen::Vector3d(0, deg(45), 0.23), 1e-15));
    EXPECT_TRUE(gravcomp_test::matricesAgree(chain.upperLimits(), Eigen::Vector3d(deg(90), deg(135), 0.56), 1e-15));
    EXPECT_NEAR(chain.mass(0) + chain.mass(1) + chain.mass(2), 0.494 + 0.750 + 0.231, 1e-15);
    // The tool point lies 0.47 m along -z3 from frame 3's origin, at every pose.
    gravcomp::Workspace<double, 3> ws(chain);
    for (const Eigen::Vector3d& q : {raven::home(), Eigen::Vector3d(deg(10), deg(60), 0.3), Eigen::Vector3d(deg(80), deg(120), 0.5)}) {
      ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, q), gravcomp::Status::Ok);
      const Eigen::Isometry3d frame3 = gravcomp::linkPose(chain, ws, 2);
      const Eigen::Vector3d expected = frame3.translation() - 0.47 * frame3.linear().col(2);
      EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::toolPosition(chain, ws), expected, 1e-15));
    }
  }
}

}  // namespace
