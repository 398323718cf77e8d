<?xml version="1.0"?>
<!--
  RAVEN II right (green) positioning arm for gravcomp.
  Kinematics: modified DH, seed (Lewis 2013) Tables 2.1-2.2, with the RAVEN II software's joint
  offsets (th1 = J1 + 25 deg, th2 = J2).
  Each joint origin is RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_offset) TransZ(d), joint 1
  premultiplied by R_B0 = R_0B^T. Root link = frame B of docs/design.md §3 (origin at the
  remote centre of motion, z up when the robot is level). Link frames link1..link3 are the DH frames;
  tool_tip is the tool point d4 = -0.47 m along z3. Joint values are the software's J coordinates.
  Masses and centres of mass: thesis Table 2.3 (the software's COMs differ slightly; see raven.cpp).
  Inertias are rough estimates (not in the thesis or the software), diagonal in the DH frames.
  Limits: the software's (shoulder 0..90 deg, elbow 45..135 deg, insertion 0.23..0.56 m); effort and
  velocity are estimates (RE40 nominal torque / speed through the transmission) that gravcomp ignores.
  Origins computed with the formulas above, written with 17 significant digits.
-->
<robot name="raven_right">
  <link name="raven_right_base"/>
  <joint name="shoulder" type="revolute">
    <parent link="raven_right_base"/>
    <child link="link1"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 -1.1344640137963142 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="1.5707963267948966" effort="24" velocity="6"/>
  </joint>
  <link name="link1">
    <inertial>
      <origin xyz="-0.007 -0.097 0.138" rpy="0 0 0"/>
      <mass value="0.494"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.0015" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="elbow" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0 0 0" rpy="1.3089969389957472 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.78539816339744828" upper="2.3561944901923448" effort="21" velocity="6.9"/>
  </joint>
  <link name="link2">
    <inertial>
      <!-- Table 2.3 prints x = +0.002; -0.002 mirrors the left arm's (and is the RAVEN software's) -->
      <origin xyz="-0.002 -0.183 0.231" rpy="0 0 0"/>
      <mass value="0.75"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="insertion" type="prismatic">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0 0 0" rpy="0 0.90757121103705152 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.23" upper="0.56" effort="380" velocity="0.38"/>
  </joint>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.231"/>
      <inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.0001"/>
    </inertial>
  </link>
  <joint name="tool" type="fixed">
    <parent link="link3"/>
    <child link="tool_tip"/>
    <origin xyz="0 0 -0.47" rpy="0 0 0"/>
  </joint>
  <link name="tool_tip"/>
</robot>
