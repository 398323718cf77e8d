// The shipped RAVEN II URDFs (urdf/raven_*.urdf) against the built-in DH model (gravcomp::raven):
// same torques to 1e-9 relative over the joint range and many gravity directions, same names,
// limits, link frames and tool point.

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "gravcomp/urdf.hpp"

namespace {

using gravcomp::raven::Arm;
using Chain3 = gravcomp::Chain<double, 3>;

constexpr double kPi = 3.14159265358979323846;
double deg(double d) { return d * kPi / 180.0; }

std::string urdfPath(Arm arm) {
  return std::string(GRAVCOMP_SOURCE_DIR) + (arm == Arm::Left ? "/urdf/raven_left.urdf" : "/urdf/raven_right.urdf");
}
const char* armName(Arm arm) { return arm == Arm::Left ? "left" : "right"; }

// docs/design.md §2: max_i |tau_i - ref_i| <= 1e-9 * max(1, max_i |ref_i|).
template <typename A, typename B>
::testing::AssertionResult agreeRelative(const A& tau, const B& ref, double tolerance = 1e-9) {
  if (tau.size() != ref.size()) return ::testing::AssertionFailure() << "sizes differ: " << tau.size() << " vs " << ref.size();
  const double scale = std::max(1.0, ref.cwiseAbs().maxCoeff());
  const double error = (tau - ref).cwiseAbs().maxCoeff();
  if (error <= tolerance * scale) return ::testing::AssertionSuccess();
  auto failure = ::testing::AssertionFailure();
  char buffer[64];
  failure << "max error " << (std::snprintf(buffer, sizeof buffer, "%.17g", error), buffer) << " > " << tolerance
          << " * " << scale << "\n  tau = [";
  for (Eigen::Index i = 0; i < tau.size(); ++i) failure << (std::snprintf(buffer, sizeof buffer, "%.17g", tau[i]), buffer) << " ";
  failure << "]\n  ref = [";
  for (Eigen::Index i = 0; i < ref.size(); ++i) failure << (std::snprintf(buffer, sizeof buffer, "%.17g", ref[i]), buffer) << " ";
  return failure << "]";
}

Eigen::Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rotY(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

// Gravity directions: the base tilted 0..25 deg about x, about y and about both, plus random
// directions and magnitudes (a base accelerating in any direction).
std::vector<Eigen::Vector3d> gravityDirections() {
  std::vector<Eigen::Vector3d> out;
  const Eigen::Vector3d level(0.0, 0.0, -9.81);
  for (double ax : {-25.0, -12.5, 0.0, 5.0, 12.5, 20.0, 25.0})
    for (double ay : {-25.0, -10.0, 0.0, 10.0, 25.0}) out.push_back(rotX(deg(ax)) * rotY(deg(ay)) * level);
  std::mt19937 rng(20240611u);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> magnitude(0.5, 25.0);
  for (int k = 0; k < 40; ++k) {
    Eigen::Vector3d v(normal(rng), normal(rng), normal(rng));
    out.push_back(magnitude(rng) * v.normalized());
  }
  return out;
}

// A grid over the joint limits (J coordinates), slightly past them at the ends too.
std::vector<Eigen::Vector3d> jointGrid() {
  std::vector<Eigen::Vector3d> out;
  for (int a = 0; a <= 6; ++a)
    for (int b = 0; b <= 6; ++b)
      for (int c = 0; c <= 4; ++c)
        out.emplace_back(deg(-5.0 + 100.0 * a / 6.0), deg(40.0 + 100.0 * b / 6.0), 0.20 + 0.40 * c / 4.0);
  return out;
}

class RavenUrdf : public ::testing::TestWithParam<Arm> {};

TEST_P(RavenUrdf, CompensationMatchesDhModelOverJointRangeAndGravityDirections) {
  const Arm arm = GetParam();
  const Chain3 dh = gravcomp::raven::chain(arm);
  const Chain3 urdf = gravcomp::loadUrdf<double, 3>(urdfPath(arm));
  const auto urdf_dynamic = gravcomp::loadUrdf<double, gravcomp::Dynamic>(urdfPath(arm));
  gravcomp::Workspace<double, 3> ws_dh(dh), ws_urdf(urdf);
  gravcomp::Workspace<double, gravcomp::Dynamic> ws_dynamic(urdf_dynamic);
  const auto gravities = gravityDirections();
  ASSERT_EQ(gravities.size(), 7u * 5u + 40u) << "7 x 5 tilts and 40 random directions";
  ASSERT_EQ(jointGrid().size(), 7u * 7u * 5u);
  int checked = 0;
  for (const Eigen::Vector3d& q : jointGrid()) {
    for (const Eigen::Vector3d& g : gravities) {
      Eigen::Vector3d ref, tau;
      Eigen::VectorXd tau_dynamic(3);
      ASSERT_EQ(gravcomp::compensation(dh, ws_dh, q, g, ref), gravcomp::Status::Ok);
      ASSERT_EQ(gravcomp::compensation(urdf, ws_urdf, q, g, tau), gravcomp::Status::Ok);
      ASSERT_EQ(gravcomp::compensation(urdf_dynamic, ws_dynamic, q, g, tau_dynamic), gravcomp::Status::Ok);
      ASSERT_TRUE(agreeRelative(tau, ref)) << armName(arm) << " arm, q = " << q.transpose() << ", g = " << g.transpose();
      ASSERT_TRUE(agreeRelative(tau_dynamic, ref)) << armName(arm) << " arm (Dynamic), q = " << q.transpose();
      ++checked;
    }
  }
  EXPECT_EQ(checked, 7 * 7 * 5 * (7 * 5 + 40)) << "every configuration under every gravity";
}

TEST_P(RavenUrdf, TorquesAreNotTrivial) {
  // Guards the comparison above: at home, level, the shoulder and elbow carry real load.
  const Arm arm = GetParam();
  const Chain3 urdf = gravcomp::loadUrdf<double, 3>(urdfPath(arm));
  const Eigen::Vector3d tau = gravcomp::compensation(urdf, gravcomp::raven::home(), gravcomp::levelGravity<double>());
  EXPECT_GT(tau.cwiseAbs().maxCoeff(), 0.1);
  // Insertion along z3 under level gravity: the force holds the mass it moves (link 3, the last)
  // against the z3 component of its weight. z3 from the tool point, which lies d3 + d4 along z3
  // from the RCM (the base origin; the tool point test below checks that geometry against DH).
  const Eigen::Vector3d q = gravcomp::raven::home();
  gravcomp::Workspace<double, 3> ws(urdf);
  ASSERT_EQ(gravcomp::forwardKinematics(urdf, ws, q), gravcomp::Status::Ok);
  const Eigen::Vector3d z3 = gravcomp::toolPosition(urdf, ws) / (q[2] + gravcomp::raven::kToolOffset);
  ASSERT_NEAR(z3.norm(), 1.0, 1e-12);
  const double carried = gravcomp::raven::chain(arm).linkMass(2);  // the DH model's mass, not the URDF's
  ASSERT_GT(carried, 0.0);
  EXPECT_NEAR(tau[2], -carried * gravcomp::levelGravity<double>().dot(z3), 1e-12) << "the insertion force";
  EXPECT_GT(std::abs(tau[2]), 0.01) << "a real load: the test above compares something";
}

TEST_P(RavenUrdf, NamesMatchDhModel) {
  const Arm arm = GetParam();
  const Chain3 dh = gravcomp::raven::chain(arm);
  const Chain3 urdf = gravcomp::loadUrdf<double, 3>(urdfPath(arm));
  const std::vector<std::string> joints{"shoulder", "elbow", "insertion"};
  EXPECT_EQ(urdf.jointNames(), joints);
  EXPECT_EQ(dh.jointNames(), joints);
  EXPECT_EQ(urdf.linkNames(), dh.linkNames());
  EXPECT_EQ(urdf.baseName(), dh.baseName());
  EXPECT_EQ(urdf.baseName(), arm == Arm::Left ? "raven_left_base" : "raven_right_base");
  EXPECT_EQ(urdf.jointType(0), gravcomp::JointType::Revolute);
  EXPECT_EQ(urdf.jointType(1), gravcomp::JointType::Revolute);
  EXPECT_EQ(urdf.jointType(2), gravcomp::JointType::Prismatic);
}

TEST_P(RavenUrdf, LimitsMatchDhModelAndSoftware) {
  const Arm arm = GetParam();
  const Chain3 dh = gravcomp::raven::chain(arm);
  const Chain3 urdf = gravcomp::loadUrdf<double, 3>(urdfPath(arm));
  const Eigen::Vector3d lower(0.0, deg(45.0), 0.23), upper(deg(90.0), deg(135.0), 0.56);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(urdf.lowerLimits()[i], dh.lowerLimits()[i], 1e-15) << "joint " << i;
    EXPECT_NEAR(urdf.upperLimits()[i], dh.upperLimits()[i], 1e-15) << "joint " << i;
    EXPECT_NEAR(urdf.lowerLimits()[i], lower[i], 1e-15) << "joint " << i;
    EXPECT_NEAR(urdf.upperLimits()[i], upper[i], 1e-15) << "joint " << i;
  }
}

TEST_P(RavenUrdf, MassPropertiesMatchDhModel) {
  const Arm arm = GetParam();
  const Chain3 dh = gravcomp::raven::chain(arm);
  const Chain3 urdf = gravcomp::loadUrdf<double, 3>(urdfPath(arm));
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(urdf.linkMass(i), dh.linkMass(i), 1e-15) << "link " << i;
    // Compiled quantities live in joint frames; both axes are z, so these are the DH frames.
    EXPECT_LT((urdf.linkCom(i) - dh.linkCom(i)).cwiseAbs().maxCoeff(), 1e-15) << "link " << i;
    EXPECT_LT((urdf.linkInertia(i) - dh.linkInertia(i)).cwiseAbs().maxCoeff(), 1e-15) << "link " << i;
  }
}

TEST_P(RavenUrdf, LinkFramesAndToolPointMatchDhModel) {
  const Arm arm = GetParam();
  const Chain3 dh = gravcomp::raven::chain(arm);
  const Chain3 urdf = gravcomp::loadUrdf<double, 3>(urdfPath(arm));
  gravcomp::Workspace<double, 3> ws_dh(dh), ws_urdf(urdf);
  for (const Eigen::Vector3d& q : jointGrid()) {
    ASSERT_EQ(gravcomp::forwardKinematics(dh, ws_dh, q), gravcomp::Status::Ok);
    ASSERT_EQ(gravcomp::forwardKinematics(urdf, ws_urdf, q), gravcomp::Status::Ok);
    const Eigen::Vector3d tool_dh = gravcomp::toolPosition(dh, ws_dh);
    const Eigen::Vector3d tool_urdf = gravcomp::toolPosition(urdf, ws_urdf);
    ASSERT_LT((tool_urdf - tool_dh).norm(), 1e-12) << armName(arm) << " arm, q = " << q.transpose();
    // Frames 0..2 share their origin at the RCM (the base origin) and frame 3 lies d3 along z3, so
    // the tool point d4 = -0.47 m further along z3 is |d3 - 0.47| from the RCM.
    ASSERT_NEAR(tool_urdf.norm(), std::abs(q[2] - 0.47), 1e-12);
    for (int i = 0; i < 3; ++i) {
      const auto pose_dh = gravcomp::linkPose(dh, ws_dh, i);
      const auto pose_urdf = gravcomp::linkPose(urdf, ws_urdf, i);
      ASSERT_LT((pose_urdf.matrix() - pose_dh.matrix()).cwiseAbs().maxCoeff(), 1e-12)
          << armName(arm) << " arm, link " << i + 1 << ", q = " << q.transpose();
    }
  }
}

TEST_P(RavenUrdf, DefaultTipIsToolTip) {
  const Arm arm = GetParam();
  const gravcomp::ChainSpec spec = gravcomp::specFromUrdfFile(urdfPath(arm));
  EXPECT_TRUE(spec.warnings.empty());
  ASSERT_EQ(spec.joints.size(), 3u);
  EXPECT_LT((spec.tool_point - Eigen::Vector3d(0.0, 0.0, gravcomp::raven::kToolOffset)).norm(), 1e-15);
  EXPECT_LT((spec.tool_point - gravcomp::raven::spec(arm).tool_point).norm(), 1e-15);

  gravcomp::UrdfOptions tool_tip;
  tool_tip.tip = "tool_tip";
  EXPECT_LT((gravcomp::specFromUrdfFile(urdfPath(arm), tool_tip).tool_point - spec.tool_point).norm(), 1e-15);

  gravcomp::UrdfOptions link3;  // ending at link3 puts the tool point at frame 3's origin
  link3.tip = "link3";
  const gravcomp::ChainSpec at_link3 = gravcomp::specFromUrdfFile(urdfPath(arm), link3);
  ASSERT_EQ(at_link3.joints.size(), 3u);
  EXPECT_LT(at_link3.tool_point.norm(), 1e-15);
}

TEST_P(RavenUrdf, JointOriginsAreAtTheRcm) {
  // a = d = 0 in every row: every joint origin coincides with the base origin at q = 0.
  const gravcomp::ChainSpec spec = gravcomp::specFromUrdfFile(urdfPath(GetParam()));
  for (const auto& joint : spec.joints) {
    EXPECT_EQ(joint.position, Eigen::Vector3d::Zero()) << joint.name;
    EXPECT_LT((joint.axis - Eigen::Vector3d::UnitZ()).norm(), 1e-15) << joint.name;
  }
}

INSTANTIATE_TEST_SUITE_P(BothArms, RavenUrdf, ::testing::Values(Arm::Left, Arm::Right),
                         [](const ::testing::TestParamInfo<Arm>& info) { return std::string(armName(info.param)); });

}  // namespace
