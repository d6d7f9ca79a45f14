<?xml version="1.0"?>
<!--
  The plant's own UR5e as a URDF, for a nominal model without model error: every body pose,
  joint axis, mass, centre of mass and inertia of the arm in scene.xml (parameter set A of
  docs/paper_facts.md#inertial-parameters, the mount body arm_base included as
  base_link_inertia), copied exactly. Joint limits and efforts as ur5e_nominal.urdf. The plant's
  joint armature (0.1 kg m^2 on every joint in scene.xml) is not a URDF quantity: a scenario
  gives it as nominal.armature: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]. The plant's joint friction and
  damping stay unmodelled. tests/model/plant_urdf_test.cc checks this file against scene.xml.

  Kinematic chain used by mmbench: base_link (the arm's mount) to tool_center, as
  ur5e_nominal.urdf.
-->
<robot name="ur5e_plant">
  <link name="base_link"/>
  <link name="base_link_inertia">
    <inertial>
      <mass value="4"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.0044333315599999999" ixy="0" ixz="0" iyy="0.0044333315599999999" iyz="0" izz="0.0071999999999999998"/>
    </inertial>
  </link>
  <link name="shoulder_link">
    <inertial>
      <mass value="3.7000000000000002"/>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <inertia ixx="0.010267500000000001" ixy="0" ixz="0" iyy="0.010267500000000001" iyz="0" izz="0.0066600000000000001"/>
    </inertial>
  </link>
  <link name="upper_arm_link">
    <inertial>
      <mass value="8.3930000000000007"/>
      <origin xyz="0 0 0.21249999999999999" rpy="0 0 0"/>
      <inertia ixx="0.13388600000000001" ixy="0" ixz="0" iyy="0.13388600000000001" iyz="0" izz="0.0151074"/>
    </inertial>
  </link>
  <link name="forearm_link">
    <inertial>
      <mass value="2.2749999999999999"/>
      <origin xyz="0 0 0.19600000000000001" rpy="0 0 0"/>
      <inertia ixx="0.031179599999999998" ixy="0" ixz="0" iyy="0.031179599999999998" iyz="0" izz="0.0040949999999999997"/>
    </inertial>
  </link>
  <link name="wrist_1_link">
    <inertial>
      <mass value="1.2190000000000001"/>
      <origin xyz="0 0.127 0" rpy="0 0 0"/>
      <inertia ixx="0.0025598999999999999" ixy="0" ixz="0" iyy="0.0025598999999999999" iyz="0" izz="0.0021941999999999999"/>
    </inertial>
  </link>
  <link name="wrist_2_link">
    <inertial>
      <mass value="1.2190000000000001"/>
      <origin xyz="0 0 0.10000000000000001" rpy="0 0 0"/>
      <inertia ixx="0.0025598999999999999" ixy="0" ixz="0" iyy="0.0025598999999999999" iyz="0" izz="0.0021941999999999999"/>
    </inertial>
  </link>
  <link name="wrist_3_link">
    <inertial>
      <mass value="0.18890000000000001"/>
      <origin xyz="0 0.077168299999999995 0" rpy="0 0 1.5707963267948966"/>
      <inertia ixx="0.00013213400000000001" ixy="0" ixz="0" iyy="9.90863e-05" iyz="0" izz="9.90863e-05"/>
    </inertial>
  </link>
  <link name="tool">
    <inertial>
      <mass value="0.10000000000000001"/>
      <origin xyz="0 0 0.029999999999999999" rpy="0 0 0"/>
      <inertia ixx="3.6000000000000001e-05" ixy="0" ixz="0" iyy="3.6000000000000001e-05" iyz="0" izz="3.6000000000000001e-05"/>
    </inertial>
  </link>
  <link name="tool_center"/>
  <joint name="base_link-base_link_inertia" type="fixed">
    <parent link="base_link"/>
    <child link="base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link_inertia"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.16250000000000001" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0.13800000000000001 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="0 -0.13100000000000001 0.42499999999999999" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.14"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="0 0 0.39219999999999999" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="6.28"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 0.1263 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="6.28"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0 0.099699999999999997" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="6.28"/>
  </joint>
  <joint name="tool_fixed" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool"/>
    <origin xyz="0 0.099599999999999994 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <joint name="tool_center_fixed" type="fixed">
    <parent link="tool"/>
    <child link="tool_center"/>
    <origin xyz="0 0 0.029999999999999999" rpy="0 0 0"/>
  </joint>
</robot>
