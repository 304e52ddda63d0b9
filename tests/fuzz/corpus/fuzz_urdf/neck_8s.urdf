<?xml version="1.0"?>
<!-- Written by trispace export-urdf from the model '8S_neck'; its cables, active joints and initial state are in neck_8s.cables.yaml (docs/urdf.md). -->
<robot name="8S_neck">
  <link name="base"/>
  <link name="c7_bone__1"/>
  <joint name="c7_bone_q1" type="revolute">
    <parent link="base"/>
    <child link="c7_bone__1"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c7_bone__2"/>
  <joint name="c7_bone_q2" type="revolute">
    <parent link="c7_bone__1"/>
    <child link="c7_bone__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <joint name="c7_bone_q3" type="revolute">
    <parent link="c7_bone__2"/>
    <child link="c7_bone"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c7_bone">
    <inertial>
      <origin xyz="-0.00684 0 0.005655" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.5e-06" ixy="0" ixz="0" iyy="7.5e-06" iyz="0" izz="1.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.003208 0 0.0090175" rpy="0 0.3417905011193034 0"/>
      <geometry><cylinder radius="0.01" length="0.01914226426000853"/></geometry>
    </visual>
  </link>
  <link name="c6_bone__1"/>
  <joint name="c6_bone_q1" type="revolute">
    <parent link="c7_bone"/>
    <child link="c6_bone__1"/>
    <origin xyz="0.006416 0 0.018035" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c6_bone__2"/>
  <joint name="c6_bone_q2" type="revolute">
    <parent link="c6_bone__1"/>
    <child link="c6_bone__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <joint name="c6_bone_q3" type="revolute">
    <parent link="c6_bone__2"/>
    <child link="c6_bone"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c6_bone">
    <inertial>
      <origin xyz="-0.009419 0 0.004065" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.5e-06" ixy="0" ixz="0" iyy="7.5e-06" iyz="0" izz="1.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0002154999999999995 0 0.0069075" rpy="0 0.031187857321246536 0"/>
      <geometry><cylinder radius="0.01" length="0.013821721528087591"/></geometry>
    </visual>
  </link>
  <link name="c5_bone__1"/>
  <joint name="c5_bone_q1" type="revolute">
    <parent link="c6_bone"/>
    <child link="c5_bone__1"/>
    <origin xyz="0.000430999999999999 0 0.013815" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c5_bone__2"/>
  <joint name="c5_bone_q2" type="revolute">
    <parent link="c5_bone__1"/>
    <child link="c5_bone__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <joint name="c5_bone_q3" type="revolute">
    <parent link="c5_bone__2"/>
    <child link="c5_bone"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c5_bone">
    <inertial>
      <origin xyz="-0.00567 0 0.00815" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.5e-06" ixy="0" ixz="0" iyy="7.5e-06" iyz="0" izz="1.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.00138 0 0.0078" rpy="0 0.1751109879225975 0"/>
      <geometry><cylinder radius="0.01" length="0.01584227256425037"/></geometry>
    </visual>
  </link>
  <link name="c4_bone__1"/>
  <joint name="c4_bone_q1" type="revolute">
    <parent link="c5_bone"/>
    <child link="c4_bone__1"/>
    <origin xyz="0.00276 0 0.0156" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c4_bone__2"/>
  <joint name="c4_bone_q2" type="revolute">
    <parent link="c4_bone__1"/>
    <child link="c4_bone__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <joint name="c4_bone_q3" type="revolute">
    <parent link="c4_bone__2"/>
    <child link="c4_bone"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c4_bone">
    <inertial>
      <origin xyz="-0.00502 0 0.01172" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.5e-06" ixy="0" ixz="0" iyy="7.5e-06" iyz="0" izz="1.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.00115 0 0.00905" rpy="0 0.1263944206791475 0"/>
      <geometry><cylinder radius="0.01" length="0.018245547402037574"/></geometry>
    </visual>
  </link>
  <link name="c3_bone__1"/>
  <joint name="c3_bone_q1" type="revolute">
    <parent link="c4_bone"/>
    <child link="c3_bone__1"/>
    <origin xyz="0.0023 0 0.0181" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c3_bone__2"/>
  <joint name="c3_bone_q2" type="revolute">
    <parent link="c3_bone__1"/>
    <child link="c3_bone__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <joint name="c3_bone_q3" type="revolute">
    <parent link="c3_bone__2"/>
    <child link="c3_bone"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c3_bone">
    <inertial>
      <origin xyz="-0.00471 0 0.00902" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.5e-06" ixy="0" ixz="0" iyy="7.5e-06" iyz="0" izz="1.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.0002700000000000005 0 0.00704" rpy="0 0.03833348522646522 0"/>
      <geometry><cylinder radius="0.01" length="0.014090351308608313"/></geometry>
    </visual>
  </link>
  <link name="c2_bone__1"/>
  <joint name="c2_bone_q1" type="revolute">
    <parent link="c3_bone"/>
    <child link="c2_bone__1"/>
    <origin xyz="0.000540000000000001 0 0.01408" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c2_bone__2"/>
  <joint name="c2_bone_q2" type="revolute">
    <parent link="c2_bone__1"/>
    <child link="c2_bone__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <joint name="c2_bone_q3" type="revolute">
    <parent link="c2_bone__2"/>
    <child link="c2_bone"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c2_bone">
    <inertial>
      <origin xyz="-0.00543 0 0.01123" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.5e-06" ixy="0" ixz="0" iyy="7.5e-06" iyz="0" izz="1.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.00073 0 0.016255" rpy="0 0.04487910355298372 0"/>
      <geometry><cylinder radius="0.01" length="0.032542767245580084"/></geometry>
    </visual>
  </link>
  <link name="c1_bone__1"/>
  <joint name="c1_bone_q1" type="revolute">
    <parent link="c2_bone"/>
    <child link="c1_bone__1"/>
    <origin xyz="0.00146 0 0.03251" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c1_bone__2"/>
  <joint name="c1_bone_q2" type="revolute">
    <parent link="c1_bone__1"/>
    <child link="c1_bone__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <joint name="c1_bone_q3" type="revolute">
    <parent link="c1_bone__2"/>
    <child link="c1_bone"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="c1_bone">
    <inertial>
      <origin xyz="-0.04245 0 -0.00352" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="7.5e-06" ixy="0" ixz="0" iyy="7.5e-06" iyz="0" izz="1.125e-05"/>
    </inertial>
    <visual>
      <origin xyz="0.000449999999999999 0 0.0057" rpy="0 0.07878396098914363 0"/>
      <geometry><cylinder radius="0.01" length="0.01143547113152755"/></geometry>
    </visual>
  </link>
  <link name="skull__1"/>
  <joint name="skull_q1" type="revolute">
    <parent link="c1_bone"/>
    <child link="skull__1"/>
    <origin xyz="0.000899999999999998 0 0.0114" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="skull__2"/>
  <joint name="skull_q2" type="revolute">
    <parent link="skull__1"/>
    <child link="skull__2"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <joint name="skull_q3" type="revolute">
    <parent link="skull__2"/>
    <child link="skull"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.1416" upper="3.1416" effort="0" velocity="0"/>
  </joint>
  <link name="skull">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 -0 0"/>
      <geometry><cylinder radius="0.01" length="0.2"/></geometry>
    </visual>
  </link>
</robot>
