<?xml version="1.0"?>
<!-- The BMArm of models/bmarm.yaml written by hand as a ROS user would: every joint turns about
     its own z axis, put in place by rpy; the shoulder is three such joints through massless
     links. The arm's links then have frames turned by Rz(pi/2) against trispace's (their x runs
     along the arm), so their numbers are those of models/bmarm.yaml with (x, y, z) -> (y, -x, z).
     tests/io/test_urdf.cpp checks it against models/bmarm.yaml. -->
<robot name="BMArm">
  <link name="world"/>

  <joint name="shoulder_x" type="revolute">
    <parent link="world"/>
    <child link="shoulder_1"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="0" velocity="2"/>
  </joint>
  <link name="shoulder_1"/>
  <joint name="shoulder_y" type="revolute">
    <parent link="shoulder_1"/>
    <child link="shoulder_2"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="0" velocity="2"/>
  </joint>
  <link name="shoulder_2"/>
  <joint name="shoulder_z" type="revolute">
    <parent link="shoulder_2"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="0" velocity="2"/>
  </joint>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.142722 -6.11879e-05 9.20007e-05" rpy="0 0 0"/>
      <mass value="0.9810187"/>
      <inertia ixx="2.0494929e-04" ixy="7.8453915e-06" ixz="-1.1791055e-05"
               iyy="0.0217208" iyz="1.3062675e-06" izz="0.0217454"/>
    </inertial>
    <visual>
      <origin xyz="0.1835 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.015" length="0.367"/></geometry>
    </visual>
  </link>

  <joint name="elbow" type="revolute">
    <parent link="upper_arm"/>
    <child link="lower_arm"/>
    <origin xyz="0.367 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1" upper="1" effort="0" velocity="2"/>
  </joint>
  <link name="lower_arm">
    <inertial>
      <origin xyz="0.0801433 -1.56661e-07 -1.28202e-07" rpy="0 0 0"/>
      <mass value="0.1313765"/>
      <inertia ixx="1.9877175e-05" ixy="0" ixz="0" iyy="4.9116366e-04" iyz="-6.5012847e-07" izz="4.9029819e-04"/>
    </inertial>
    <visual>
      <origin xyz="0.1215 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.01" length="0.243"/></geometry>
    </visual>
  </link>
</robot>
