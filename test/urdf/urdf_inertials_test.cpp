// rewriteInertials(): only the named links' <inertial> changes, whatever the file's formatting;
// the result loads with the new masses; names are compared as an XML parser reads them.
#include <string>

#include <gtest/gtest.h>

#include "gravcomp/urdf.hpp"
#include "gravcomp/urdf_inertials.hpp"

namespace {

const char* kUrdf = R"(<?xml version="1.0"?>
<!-- a comment that mentions <link name="a"> and <inertial> -->
<robot name="r">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="5" velocity="1"/></joint>
  <link name='a'>
    <visual><geometry><box size="1 1 1"/></geometry></visual>
    <inertial><origin xyz="0 0 0.1"/><mass value="1"/><inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>
  </link>
  <joint name="j2" type="revolute"><parent link="a"/><child link="b&amp;c"/><origin xyz="0.5 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="5" velocity="1"/></joint>
  <link name="b&amp;c"/>
  <joint name="fix" type="fixed"><parent link="b&amp;c"/><child link="tool"/><origin xyz="0.2 0 0"/></joint>
  <link name="tool"><inertial><mass value="0.3"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <gazebo reference="a"><material>Gazebo/Red</material></gazebo>
</robot>
)";

TEST(UrdfInertials, OnlyTheNamedInertialsChange) {
  gravcomp::LinkInertial a{"a", 2.5, Eigen::Vector3d(0.01, 0.02, 0.03), 0.2 * Eigen::Matrix3d::Identity()};
  gravcomp::LinkInertial bc{"b&c", 0.7, Eigen::Vector3d(0.1, 0, 0), 0.01 * Eigen::Matrix3d::Identity()};
  const std::string out = gravcomp::rewriteInertials(kUrdf, {a, bc}, {"tool"}, "test");
  const gravcomp::ChainSpec spec = gravcomp::specFromUrdfString(out, {}, "rewritten");
  ASSERT_EQ(spec.joints.size(), 2u);
  EXPECT_DOUBLE_EQ(spec.joints[0].link.mass, 2.5);
  EXPECT_TRUE(spec.joints[0].link.com.isApprox(Eigen::Vector3d(0.01, 0.02, 0.03)));
  EXPECT_DOUBLE_EQ(spec.joints[1].link.mass, 0.7);  // the tool's 0.3 kg cleared: not counted twice
  EXPECT_TRUE(spec.joints[1].link.com.isApprox(Eigen::Vector3d(0.1, 0, 0)));
  for (const char* kept : {"<!-- a comment that mentions <link name=\"a\"> and <inertial> -->", "<gazebo reference=\"a\"><material>Gazebo/Red</material></gazebo>",
                           "<visual><geometry><box size=\"1 1 1\"/></geometry></visual>"})
    EXPECT_NE(out.find(kept), std::string::npos) << kept;
}

TEST(UrdfInertials, AMissingLinkIsAnError) {
  gravcomp::LinkInertial nobody{"nobody", 1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
  EXPECT_THROW(gravcomp::rewriteInertials(kUrdf, {nobody}, {}, "test"), gravcomp::UrdfError);
  EXPECT_THROW(gravcomp::rewriteInertials("<robot><link name=\"a\">", {{"a", 1.0, {}, {}}}, {}, "test"), gravcomp::UrdfError);
  EXPECT_THROW(gravcomp::rewriteInertials("<robot><!-- <link name=\"a\"/>", {{"a", 1.0, {}, {}}}, {}, "test"), gravcomp::UrdfError);
}

}  // namespace
