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
    <origi