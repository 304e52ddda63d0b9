<?xml version="1.0"?>
<!-- Written by trispace export-urdf from the model 'FASTKIT-Planar'; its cables, active joints and initial state are in fastkit_planar.cables.yaml (docs/urdf.md). -->
<robot name="FASTKIT-Planar">
  <link name="base"/>
  <link name="mobile_base_1__1"/>
  <joint name="mobile_base_1_q1" type="prismatic">
    <parent link="base"/>
    <child link="mobile_base_1__1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-10" upper="10" effort="300" velocity="0"/>
  </joint>
  <link name="mobile_base_1__2"/>
  <joint name="mobile_base_1_q2" type="prismatic">
    <parent link="mobile_base_1__1"/>
    <child link="mobile_base_1__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-10" upper="10" effort="300" velocity="0"/>
  </joint>
  <joint name="mobile_base_1_q3" type="revolute">
    <parent link="mobile_base_1__2"/>
    <child link="mobile_base_1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="100" velocity="0"/>
  </joint>
  <link name="mobile_base_1">
    <inertial>
      <origin xyz="0 0 0.35" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <origin xyz="0 0 1" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.01" length="2"/></geometry>
    </visual>
  </link>
  <joint name="mobile_base_2_joint" type="prismatic">
    <parent link="mobile_base_1"/>
    <child link="mobile_base_2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="2" upper="4" effort="300" velocity="0"/>
  </joint>
  <link name="mobile_base_2">
    <inertial>
      <origin xyz="0 0 0.35" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <origin xyz="0 0 1" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.01" length="2"/></geometry>
    </visual>
  </link>
  <link name="platform__1"/>
  <joint name="platform_q1" type="prismatic">
    <parent link="mobile_base_1"/>
    <child link="platform__1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.5" upper="2.5" effort="0" velocity="0"/>
  </joint>
  <link name="platform__2"/>
  <joint name="platform_q2" type="prismatic">
    <parent link="platform__1"/>
    <child link="platform__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2" effort="0" velocity="0"/>
  </joint>
  <joint name="platform_q3" type="revolute">
    <parent link="platform__2"/>
    <child link="platform"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
  </link>
</robot>
