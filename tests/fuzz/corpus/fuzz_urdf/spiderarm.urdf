<?xml version="1.0"?>
<!-- Written by trispace export-urdf from the model 'SpiderArm'; its cables, active joints and initial state are in spiderarm.cables.yaml (docs/urdf.md). -->
<robot name="SpiderArm">
  <link name="base"/>
  <link name="platform__1"/>
  <joint name="platform_q1" type="prismatic">
    <parent link="base"/>
    <child link="platform__1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0" upper="2.28" effort="0" velocity="0"/>
  </joint>
  <link name="platform__2"/>
  <joint name="platform_q2" type="prismatic">
    <parent link="platform__1"/>
    <child link="platform__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="2.28" effort="0" velocity="0"/>
  </joint>
  <link name="platform__3"/>
  <joint name="platform_q3" type="prismatic">
    <parent link="platform__2"/>
    <child link="platform__3"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="2.28" effort="0" velocity="0"/>
  </joint>
  <link name="platform__4"/>
  <joint name="platform_q4" type="revolute">
    <parent link="platform__3"/>
    <child link="platform__4"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.1" upper="0.1" effort="0" velocity="0"/>
  </joint>
  <link name="platform__5"/>
  <joint name="platform_q5" type="revolute">
    <parent link="platform__4"/>
    <child link="platform__5"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.1" upper="0.1" effort="0" velocity="0"/>
  </joint>
  <joint name="platform_q6" type="revolute">
    <parent link="platform__5"/>
    <child link="platform"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.1" upper="0.1" effort="0" velocity="0"/>
  </joint>
  <link name="platform">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="10"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1705" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.01" length="0.341"/></geometry>
    </visual>
  </link>
  <joint name="shoulder_joint" type="revolute">
    <parent link="platform"/>
    <child link="shoulder"/>
    <origin xyz="0 0 0.341" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="56" velocity="0"/>
  </joint>
  <link name="shoulder">
    <inertial>
      <origin xyz="0 0 -0.02" rpy="0 0 0"/>
      <mass value="2"/>
      <inertia ixx="0.5" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.5"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0599 -0.01" rpy="-1.7362157134611667 0 0"/>
      <geometry><cylinder radius="0.01" length="0.12145797627163069"/></geometry>
    </visual>
  </link>
  <joint name="upper_arm_joint" type="revolute">
    <parent link="shoulder"/>
    <child link="upper_arm"/>
    <origin xyz="0 0.1198 -0.02" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="56" velocity="0"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.1136 -0.0041 0" rpy="0 0 0"/>
      <mass value="3.42"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0.5"/>
    </inertial>
    <visual>
      <origin xyz="0.1275 -0.04625 0" rpy="1.5707963267948954 1.222812724623063 1.2228127246230618"/>
      <geometry><cylinder radius="0.01" length="0.2712586404153792"/></geometry>
    </visual>
  </link>
  <joint name="forearm_joint" type="revolute">
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <origin xyz="0.255 -0.0925 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="28" velocity="0"/>
  </joint>
  <link name="forearm">
    <inertial>
      <origin xyz="0.1633 -0.0035 0" rpy="0 0 0"/>
      <mass value="1.26"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.5" iyz="0" izz="0.5"/>
    </inertial>
    <visual>
      <origin xyz="0.11225 -0.0035 0" rpy="1.5707963267948895 1.539626024723159 1.539626024723152"/>
      <geometry><cylinder radius="0.01" length="0.22460910489114194"/></geometry>
    </visual>
  </link>
  <joint name="wrist1_joint" type="revolute">
    <parent link="forearm"/>
    <child link="wrist1"/>
    <origin xyz="0.2245 -0.007 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="12" velocity="0"/>
  </joint>
  <link name="wrist1">
    <inertial>
      <origin xyz="0 0.0851 -0.01" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0396 -0.0215" rpy="-2.0681947689705824 0 0"/>
      <geometry><cylinder radius="0.01" length="0.09012014203273318"/></geometry>
    </visual>
  </link>
  <joint name="wrist2_joint" type="revolute">
    <parent link="wrist1"/>
    <child link="wrist2"/>
    <origin xyz="0 0.0792 -0.043" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="12" velocity="0"/>
  </joint>
  <link name="wrist2">
    <inertial>
      <origin xyz="0 -0.01 -0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <origin xyz="0 0.0215 -0.02025" rpy="-2.3262633118385363 0 0"/>
      <geometry><cylinder radius="0.01" length="0.05906987387831465"/></geometry>
    </visual>
  </link>
  <joint name="wrist3_joint" type="revolute">
    <parent link="wrist2"/>
    <child link="wrist3"/>
    <origin xyz="0 0.043 -0.0405" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="12" velocity="0"/>
  </joint>
  <link name="wrist3">
    <inertial>
      <origin xyz="0 0.0163 0" rpy="0 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/>
    </inertial>
    <visual>
      <origin xyz="0 0.01625 0" rpy="-1.5707963267948963 0 0"/>
      <geometry><cylinder radius="0.01" length="0.0325"/></geometry>
    </visual>
  </link>
</robot>
