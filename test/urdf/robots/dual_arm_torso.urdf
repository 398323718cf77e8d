<?xml version="1.0"?>
<!-- A dual-arm torso: a world frame, a pedestal, a waist joint, two 7-DOF arms and a pan-tilt
     head. The chain to one hand passes through the waist, so the other arm and the head load it:
     they become folded joints. Used by the tests of folded joints moved at run time. -->
<robot name="dual_arm_torso">
  <link name="world"/>
  <joint name="world_to_pedestal" type="fixed">
    <parent link="world"/>
    <child link="pedestal"/>
    <origin xyz="0 0 0.0" rpy="0 0 0"/>
  </joint>
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.4" rpy="0 0 0"/>
      <mass value="40.0"/>
      <inertia ixx="3.0" ixy="0" ixz="0" iyy="3.0" iyz="0" izz="0.8"/>
    </inertial>
  </link>
  <joint name="waist_joint" type="revolute">
    <parent link="pedestal"/>
    <child link="torso"/>
    <origin xyz="0 0 0.9" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.0" upper="3.0" effort="200" velocity="1.0"/>
  </joint>
  <link name="torso">
    <inertial>
      <origin xyz="0.02 0 0.3" rpy="0 0 0"/>
      <mass value="12.0"/>
      <inertia ixx="0.5" ixy="0.0" ixz="0.01" iyy="0.45" iyz="0.0" izz="0.2"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/torso.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso"/>
    <child link="head_pan_link"/>
    <origin xyz="0 0 0.62" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5" upper="1.5" effort="5" velocity="1"/>
  </joint>
  <link name="head_pan_link">
    <inertial>
      <origin xyz="0 0 0.03" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0.03 0 0.08" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.8" upper="0.8" effort="5" velocity="1"/>
  </joint>
  <link name="head_tilt_link">
    <inertial>
      <origin xyz="0.05 0 0.04" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.006" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <joint name="left_arm_1_joint" type="revolute">
    <parent link="torso"/>
    <child link="left_arm_1_link"/>
    <origin xyz="0.05 0.22 0.48" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="left_arm_1_link">
    <inertial>
      <origin xyz="0 0.03 0.06" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="left_arm_2_joint" type="revolute">
    <parent link="left_arm_1_link"/>
    <child link="left_arm_2_link"/>
    <origin xyz="0 0.08 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="left_arm_2_link">
    <inertial>
      <origin xyz="0.0 0.02 0.14" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.022000000000000002" ixy="0" ixz="0" iyy="0.022000000000000002" iyz="0" izz="0.0088"/>
    </inertial>
  </link>
  <joint name="left_arm_3_joint" type="revolute">
    <parent link="left_arm_2_link"/>
    <child link="left_arm_3_link"/>
    <origin xyz="0 0 0.28" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="left_arm_3_link">
    <inertial>
      <origin xyz="0.0 0.0 0.12" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.019" ixy="0" ixz="0" iyy="0.019" iyz="0" izz="0.0076"/>
    </inertial>
  </link>
  <joint name="left_arm_4_joint" type="revolute">
    <parent link="left_arm_3_link"/>
    <child link="left_arm_4_link"/>
    <origin xyz="0 0.0 0.26" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="left_arm_4_link">
    <inertial>
      <origin xyz="0.0 -0.01 0.11" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.016" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.0064"/>
    </inertial>
  </link>
  <joint name="left_arm_5_joint" type="revolute">
    <parent link="left_arm_4_link"/>
    <child link="left_arm_5_link"/>
    <origin xyz="0 0 0.24" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="left_arm_5_link">
    <inertial>
      <origin xyz="0.0 0.0 0.08" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.0048"/>
    </inertial>
  </link>
  <joint name="left_arm_6_joint" type="revolute">
    <parent link="left_arm_5_link"/>
    <child link="left_arm_6_link"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="left_arm_6_link">
    <inertial>
      <origin xyz="0.0 0.01 0.03" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.0032"/>
    </inertial>
  </link>
  <joint name="left_arm_7_joint" type="revolute">
    <parent link="left_arm_6_link"/>
    <child link="left_arm_7_link"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="left_arm_7_link">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <joint name="left_hand_joint" type="fixed">
    <parent link="left_arm_7_link"/>
    <child link="left_hand"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="left_hand">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
  <joint name="right_arm_1_joint" type="revolute">
    <parent link="torso"/>
    <child link="right_arm_1_link"/>
    <origin xyz="0.05 -0.22 0.48" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="right_arm_1_link">
    <inertial>
      <origin xyz="0 -0.03 0.06" rpy="0 0 0"/>
      <mass value="2.5"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.025" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="right_arm_2_joint" type="revolute">
    <parent link="right_arm_1_link"/>
    <child link="right_arm_2_link"/>
    <origin xyz="0 -0.08 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="right_arm_2_link">
    <inertial>
      <origin xyz="0.0 -0.02 0.14" rpy="0 0 0"/>
      <mass value="2.2"/>
      <inertia ixx="0.022000000000000002" ixy="0" ixz="0" iyy="0.022000000000000002" iyz="0" izz="0.0088"/>
    </inertial>
  </link>
  <joint name="right_arm_3_joint" type="revolute">
    <parent link="right_arm_2_link"/>
    <child link="right_arm_3_link"/>
    <origin xyz="0 0 0.28" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="right_arm_3_link">
    <inertial>
      <origin xyz="0.0 -0.0 0.12" rpy="0 0 0"/>
      <mass value="1.9"/>
      <inertia ixx="0.019" ixy="0" ixz="0" iyy="0.019" iyz="0" izz="0.0076"/>
    </inertial>
  </link>
  <joint name="right_arm_4_joint" type="revolute">
    <parent link="right_arm_3_link"/>
    <child link="right_arm_4_link"/>
    <origin xyz="0 -0.0 0.26" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="right_arm_4_link">
    <inertial>
      <origin xyz="0.0 0.01 0.11" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.016" ixy="0" ixz="0" iyy="0.016" iyz="0" izz="0.0064"/>
    </inertial>
  </link>
  <joint name="right_arm_5_joint" type="revolute">
    <parent link="right_arm_4_link"/>
    <child link="right_arm_5_link"/>
    <origin xyz="0 0 0.24" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="right_arm_5_link">
    <inertial>
      <origin xyz="0.0 -0.0 0.08" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.012" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.0048"/>
    </inertial>
  </link>
  <joint name="right_arm_6_joint" type="revolute">
    <parent link="right_arm_5_link"/>
    <child link="right_arm_6_link"/>
    <origin xyz="0 0 0.18" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="right_arm_6_link">
    <inertial>
      <origin xyz="0.0 -0.01 0.03" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.008" ixy="0" ixz="0" iyy="0.008" iyz="0" izz="0.0032"/>
    </inertial>
  </link>
  <joint name="right_arm_7_joint" type="revolute">
    <parent link="right_arm_6_link"/>
    <child link="right_arm_7_link"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="60" velocity="1.2"/>
  </joint>
  <link name="right_arm_7_link">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.0016"/>
    </inertial>
  </link>
  <joint name="right_hand_joint" type="fixed">
    <parent link="right_arm_7_link"/>
    <child link="right_hand"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="right_hand">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.7"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.0008"/>
    </inertial>
  </link>
</robot>
