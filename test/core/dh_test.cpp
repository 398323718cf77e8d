// specFromModifiedDH(): random modified-DH tables (revolute and prismatic, offsets, a base rotation,
// a tool point) against the plain product of RotX(alpha) TransX(a) RotZ(theta + q) TransZ(d [+ q]).

#include <cmath>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "gravcomp/gravcomp.hpp"
#include "random_chain.hpp"
#include "reference_model.hpp"
#include "torque_compare.hpp"

namespace {

using gravcomp::DHRow;
using gravcomp::JointType;

Eigen::Matrix4d rotX(double a) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.block<2, 2>(1, 1) << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return t;
}
Eigen::Matrix4d rotZ(double a) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t.block<2, 2>(0, 0) << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return t;
}
Eigen::Matrix4d transX(double x) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(0, 3) = x;
  return t;
}
Eigen::Matrix4d transZ(double z) {
  Eigen::Matrix4d t = Eigen::Matrix4d::Identity();
  t(2, 3) = z;
  return t;
}

TEST(ModifiedDH, FramesMatchTheDHProduct) {
  for (std::uint64_t seed = 7000; seed < 7020; ++seed) {
    SCOPED_TRACE(::testing::Message() << "seed " << seed);
    gravcomp_test::RandomChainGenerator random(seed);
    const int n = random.integer(1, 8);
    std::vector<DHRow> rows(static_cast<std::size_t>(n));
    for (DHRow& row : rows) {
      row.type = random.chance(0.3) ? JointType::Prismatic : JointType::Revolute;
      row.alpha = random.uniform(-3.2, 3.2);
      row.a = random.uniform(-0.5, 0.5);
      row.theta = random.uniform(-3.2, 3.2);
      row.d = random.uniform(-0.5, 0.5);
      row.link.mass = random.uniform(0.1, 5.0);
      row.link.com = random.vector(0.3);
      row.link.inertia = random.inertia(row.link.mass);
    }
    const Eigen::Vector3d tool = random.vector(0.3);
    const Eigen::Matrix3d r_b0 = random.rotation();
    const gravcomp::ChainSpec spec = gravcomp::specFromModifiedDH(rows, tool, r_b0, "dh_base");
    EXPECT_EQ(spec.base_name, "dh_base");
    ASSERT_EQ(spec.joints.size(), rows.size());
    EXPECT_EQ(spec.joints[0].name, "joint1");

    const Eigen::VectorXd q = random.jointPositions(spec);
    Eigen::Matrix4d x = Eigen::Matrix4d::Identity();
    x.topLeftCorner<3, 3>() = r_b0;
    std::vector<Eigen::Matrix4d> frames;
    for (int i = 0; i < n; ++i) {
      const DHRow& row = rows[static_cast<std::size_t>(i)];
      const bool revolute = row.type == JointType::Revolute;
      x = x * rotX(row.alpha) * transX(row.a) * rotZ(row.theta + (revolute ? q[i] : 0.0)) *
          transZ(row.d + (revolute ? 0.0 : q[i]));
      frames.push_back(x);
    }
    // The spec, read with URDF semantics by the test's own kinematics, gives the DH frames...
    const auto reference = gravcomp_test::linkTransforms<double>(spec, q);
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE(gravcomp_test::matricesAgree(reference[static_cast<std::size_t>(i)], frames[static_cast<std::size_t>(i)], 1e-12)) << i;
    // ... and so does the compiled chain.
    const gravcomp::Chain<double, gravcomp::Dynamic> chain(spec);
    gravcomp::Workspace<double, gravcomp::Dynamic> ws(chain);
    ASSERT_EQ(gravcomp::forwardKinematics(chain, ws, q), gravcomp::Status::Ok);
    for (int i = 0; i < n; ++i)
      EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::linkPose(chain, ws, i).matrix(), frames[static_cast<std::size_t>(i)], 1e-12)) << i;
    const Eigen::Vector3d tool_b = frames.back().topLeftCorner<3, 3>() * tool + frames.back().topRightCorner<3, 1>();
    EXPECT_TRUE(gravcomp_test::matricesAgree(gravcomp::toolPosition(chain, ws), tool_b, 1e-12));
  }
}

}  // namespace
