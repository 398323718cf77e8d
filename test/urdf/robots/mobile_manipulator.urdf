<?xml version="1.0"?>
<!-- A mobile manipulator as such robots are described: an odometry frame with a floating joint,
     wheels, a prismatic torso lift, a pan-tilt head, a 6-DOF arm and a two-finger gripper with a
     mimic joint. Two links carry inertias gravity compensation never uses and a real robot's
     file does have: a negative principal moment (an antenna) and one that breaks the triangle
     inequality (a sensor mount). Used by the tests of UrdfOptions::base and folded joints. -->
<robot name="mobile_manipulator">
  <link name="odom"/>
  <joint name="odom_to_base" type="floating">
    <parent link="odom"/>
    <child link="base_footprint"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <link name="base_footprint"/>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <inertial>
      <origin xyz="0.02 0 0.12" rpy="0 0 0"/>
      <mass value="25.0"/>
      <inertia ixx="1.2" ixy="0.01" ixz="0.02" iyy="1.5" iyz="0.0" izz="2.1"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/base_link.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="wheel_left_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_left_link"/>
    <origin xyz="0 0.22 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_left_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="wheel_right_joint" type="continuous">
    <parent link="base_link"/>
    <child link="wheel_right_link"/>
    <origin xyz="0 -0.22 0" rpy="-1.5708 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="wheel_right_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="caster_joint" type="fixed">
    <parent link="base_link"/>
    <child link="caster_link"/>
    <origin xyz="-0.25 0 -0.05" rpy="0 0 0"/>
  </joint>
  <link name="caster_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.3"/>
      <inertia ixx="0.0001" ixy="0" ixz="0" iyy="0.0001" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="base_antenna_joint" type="fixed">
    <parent link="base_link"/>
    <child link="base_antenna_link"/>
    <origin xyz="-0.2 0.1 0.3" rpy="0 0 0"/>
  </joint>
  <link name="base_antenna_link">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="0.01"/>
      <inertia ixx="2.4e-06" ixy="0" ixz="0" iyy="-3.53486e-08" iyz="0" izz="2.1e-06"/>
    </inertial>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/>
    <child link="torso_lift_link"/>
    <origin xyz="-0.05 0 0.38" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.35" effort="400" velocity="0.05"/>
  </joint>
  <link name="torso_lift_link">
    <inertial>
      <origin xyz="0.01 0.0 0.25" rpy="0 0 0"/>
      <mass value="9.5"/>
      <inertia ixx="0.35" ixy="0.001" ixz="-0.003" iyy="0.33" iyz="0.002" izz="0.08"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/torso_lift_link.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="torso_antenna_joint" type="fixed">
    <parent link="torso_lift_link"/>
    <child link="torso_antenna_link"/>
    <origin xyz="-0.1 -0.12 0.55" rpy="0 0 0"/>
  </joint>
  <link name="torso_antenna_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.02"/>
      <inertia ixx="3.1e-06" ixy="0" ixz="0" iyy="-3.53486e-08" iyz="0" izz="2.9e-06"/>
    </inertial>
  </link>
  <joint name="sensor_mount_joint" type="fixed">
    <parent link="torso_lift_link"/>
    <child link="sensor_mount_link"/>
    <origin xyz="0.12 0 0.61" rpy="0 0.3 0"/>
  </joint>
  <link name="sensor_mount_link">
    <inertial>
      <origin xyz="0.01 0 0.01" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="head_pan_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="head_pan_link"/>
    <origin xyz="0.02 0 0.7" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.6" upper="2.6" effort="6" velocity="1.5"/>
  </joint>
  <link name="head_pan_link">
    <inertial>
      <origin xyz="0.01 0 0.05" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="head_tilt_joint" type="revolute">
    <parent link="head_pan_link"/>
    <child link="head_tilt_link"/>
    <origin xyz="0.07 0 0.12" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.9" upper="0.8" effort="6" velocity="1.5"/>
  </joint>
  <link name="head_tilt_link">
    <inertial>
      <origin xyz="0.06 0.0 0.02" rpy="0 0 0"/>
      <mass value="1.4"/>
      <inertia ixx="0.004" ixy="0" ixz="0.0005" iyy="0.003" iyz="0" izz="0.004"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/head_tilt_link.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_1_joint" type="revolute">
    <parent link="torso_lift_link"/>
    <child link="arm_1_link"/>
    <origin xyz="0.15 0.0 0.45" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7" upper="2.7" effort="40" velocity="1.5"/>
  </joint>
  <link name="arm_1_link">
    <inertial>
      <origin xyz="0.04 0 0.05" rpy="0 0 0"/>
      <mass value="2.1"/>
      <inertia ixx="0.008" ixy="0" ixz="0.001" iyy="0.009" iyz="0" izz="0.006"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/arm_1_link.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/>
    <child link="arm_2_link"/>
    <origin xyz="0.1 0 0.08" rpy="1.5708 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7" upper="2.7" effort="40" velocity="1.5"/>
  </joint>
  <link name="arm_2_link">
    <inertial>
      <origin xyz="0.12 0.0 0.0" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/arm_2_link.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/>
    <child link="arm_3_link"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7" upper="2.7" effort="40" velocity="1.5"/>
  </joint>
  <link name="arm_3_link">
    <inertial>
      <origin xyz="0.1 0.01 0.0" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.002" ixy="0.0003" ixz="0" iyy="0.009" iyz="0" izz="0.009"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/arm_3_link.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/>
    <child link="arm_4_link"/>
    <origin xyz="0.2 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7" upper="2.7" effort="40" velocity="1.5"/>
  </joint>
  <link name="arm_4_link">
    <inertial>
      <origin xyz="0.0 0.0 0.05" rpy="0 0 0"/>
      <mass value="1.1"/>
      <inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/arm_4_link.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/>
    <child link="arm_5_link"/>
    <origin xyz="0 0 0.1" rpy="0 -1.5708 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7" upper="2.7" effort="40" velocity="1.5"/>
  </joint>
  <link name="arm_5_link">
    <inertial>
      <origin xyz="0.05 0.0 0.0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/arm_5_link.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/>
    <child link="arm_6_link"/>
    <origin xyz="0.08 0 0" rpy="0 1.5708 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.7" upper="2.7" effort="40" velocity="1.5"/>
  </joint>
  <link name="arm_6_link">
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.0004" ixy="0" ixz="0" iyy="0.0004" iyz="0" izz="0.0003"/>
    </inertial>
    <visual>
      <geometry><mesh filename="package://robot_description/meshes/arm_6_link.dae"/></geometry>
    </visual>
    <collision>
      <geometry><cylinder radius="0.05" length="0.2"/></geometry>
    </collision>
  </link>
  <joint name="gripper_joint" type="fixed">
    <parent link="arm_6_link"/>
    <child link="gripper_link"/>
    <origin xyz="0 0 0.06" rpy="0 0 0"/>
  </joint>
  <link name="gripper_link">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.6"/>
      <inertia ixx="0.0008" ixy="0" ixz="0" iyy="0.0006" iyz="0" izz="0.0005"/>
    </inertial>
  </link>
  <joint name="finger_left_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="finger_left_link"/>
    <origin xyz="0 0.01 0.09" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.05"/>
  </joint>
  <link name="finger_left_link">
    <inertial>
      <origin xyz="0 0.01 0.02" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="4e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="finger_right_joint" type="prismatic">
    <parent link="gripper_link"/>
    <child link="finger_right_link"/>
    <origin xyz="0 -0.01 0.09" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" effort="20" velocity="0.05"/>
    <mimic joint="finger_left_joint" multiplier="1.0" offset="0.0"/>
  </joint>
  <link name="finger_right_link">
    <inertial>
      <origin xyz="0 -0.01 0.02" rpy="0 0 0"/>
      <mass value="0.12"/>
      <inertia ixx="4e-05" ixy="0" ixz="0" iyy="3e-05" iyz="0" izz="2e-05"/>
    </inertial>
  </link>
  <joint name="tool_joint" type="fixed">
    <parent link="gripper_link"/>
    <child link="tool_frame"/>
    <origin xyz="0 0 0.14" rpy="0 0 0"/>
  </joint>
  <link name="tool_frame"/>
  <transmission name="arm_1_trans"><type>transmission_interface/SimpleTransmission</type><joint name="arm_1_joint"><hardwareInterface>EffortJointInterface</hardwareInterface></joint><actuator name="arm_1_motor"><mechanicalReduction>100</mechanicalReduction></actuator></transmission>
  <gazebo reference="base_link"><material>Gazebo/Grey</material></gazebo>
</robot>
