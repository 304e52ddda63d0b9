<?xml version="1.0" encoding="utf-8"?>
<!-- trispace test fixture: every joint type CASPR and trispace share, actuated joints,
     inertia about the joint, odd link names (written for tests/io/test_caspr.cpp). -->
<bodies_system>
    <links display_range="-1 1 -1 1 0 2" view_angle="-37 32">
      <link_rigid num="1" name="Platform">
        <joint type="SPATIAL_EULER_XYZ" q_initial="0.5 0.5 0.5 0 0 0" q_min="0 0 0 -1 -1 -1" q_max="1 1 1 1 1 1"/>
        <physical>
          <mass>5.0</mass>
          <com_location>0.0 0.0 0.1</com_location>
          <end_location>0 0 0.2</end_location>
          <inertia ref="com">
            <Ixx>0.5</Ixx>
            <Iyy>0.6</Iyy>
            <Izz>0.7</Izz>
            <Ixy>0.01</Ixy>
            <Ixz>0.02</Ixz>
            <Iyz>0.03</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>0</num>
          <location>0 0 0</location>
        </parent>
      </link_rigid>
      <link_rigid num="2" name="Upper Arm">
        <joint type="R_W" q_initial="0.1" q_min="-1.5" q_max="1.5"/>
        <physical>
          <mass>1.0</mass>
          <com_location>0 0.15 0</com_location>
          <end_location>0 0.3 0</end_location>
          <inertia ref="com">
            <Ixx>0.02</Ixx>
            <Iyy>0.002</Iyy>
            <Izz>0.021</Izz>
            <Ixy>-0.0001</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0.0002</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>1</num>
          <location>0 0 0.2</location>
        </parent>
      </link_rigid>
      <link_rigid num="3" name="Arm">
        <joint type="R_Y" q_initial="0.2" q_min="-1.5" q_max="1.5"/>
        <physical>
          <mass>0.8</mass>
          <com_location>0 0.1 0</com_location>
          <end_location>0 0.2 0</end_location>
          <inertia ref="com">
            <Ixx>0.01</Ixx>
            <Iyy>0.001</Iyy>
            <Izz>0.011</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>2</num>
          <location>0 0.3 0</location>
        </parent>
      </link_rigid>
      <link_rigid num="4" name="Arm">
        <joint type="R_Z" actuated="true" q_initial="0.3" q_min="-Inf" q_max="Inf"/>
        <physical>
          <mass>0.5</mass>
          <com_location>0.05 0 0</com_location>
          <end_location>0.1 0 0</end_location>
          <inertia ref="com">
            <Ixx>0.001</Ixx>
            <Iyy>0.004</Iyy>
            <Izz>0.004</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>3</num>
          <location>0 0.2 0</location>
        </parent>
      </link_rigid>
      <link_rigid num="5" name="2nd slider">
        <joint type="P_X" q_initial="0.1" q_min="-0.5" q_max="0.5"/>
        <physical>
          <mass>0.4</mass>
          <com_location>0 0 0</com_location>
          <end_location>0.1 0 0</end_location>
          <inertia ref="com">
            <Ixx>0.001</Ixx>
            <Iyy>0.001</Iyy>
            <Izz>0.001</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>1</num>
          <location>0.1 0 0</location>
        </parent>
      </link_rigid>
      <link_rigid num="6" name="base">
        <joint type="P_Y" q_initial="0.2" q_min="-0.5" q_max="0.5"/>
        <physical>
          <mass>0.3</mass>
          <com_location>0 0 0</com_location>
          <end_location>0 0.1 0</end_location>
          <inertia ref="com">
            <Ixx>0.001</Ixx>
            <Iyy>0.001</Iyy>
            <Izz>0.001</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>5</num>
          <location>0.1 0 0</location>
        </parent>
      </link_rigid>
      <link_rigid num="7">
        <joint type="P_Z" q_initial="0.3" q_min="-0.5" q_max="0.5"/>
        <physical>
          <mass>0.2</mass>
          <com_location>0 0 0</com_location>
          <end_location>0 0 0.1</end_location>
          <inertia ref="com">
            <Ixx>0.001</Ixx>
            <Iyy>0.001</Iyy>
            <Izz>0.001</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>6</num>
          <location>0 0.1 0</location>
        </parent>
      </link_rigid>
      <link_rigid num="8" name="Mobile base">
        <joint type="PLANAR_XY" actuated="true" q_initial="0 0 0" q_min="-10 -10 -3.1416" q_max="10 10 3.1416"/>
        <physical>
          <mass>10</mass>
          <com_location>0 0 0.35</com_location>
          <end_location>0 0 2</end_location>
          <inertia ref="com">
            <Ixx>1.0</Ixx>
            <Iyy>1.0</Iyy>
            <Izz>0.1</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>0</num>
          <location>0 0 0</location>
        </parent>
      </link_rigid>
      <link_rigid num="9" name="Carriage">
        <joint type="PLANAR_XZ" q_initial="1.5 1.0 0" q_min="0.5 0 -3.1416" q_max="2.5 2 3.1416"/>
        <physical>
          <mass>1</mass>
          <com_location>0 0 0</com_location>
          <end_location>0 0 0</end_location>
          <inertia ref="com">
            <Ixx>0.1</Ixx>
            <Iyy>0.1</Iyy>
            <Izz>0.1</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>8</num>
          <location>0 0 0</location>
        </parent>
      </link_rigid>
      <link_rigid num="10" name="Slider-YZ">
        <joint type="PLANAR_YZ" q_initial="0 0 0" q_min="-1 -1 -1" q_max="1 1 1"/>
        <physical>
          <mass>0.5</mass>
          <com_location>0 0.1 0</com_location>
          <end_location>0 0.2 0</end_location>
          <inertia ref="com">
            <Ixx>0.01</Ixx>
            <Iyy>0.01</Iyy>
            <Izz>0.01</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>9</num>
          <location>0.1 0 0</location>
        </parent>
      </link_rigid>
      <link_rigid num="11" name="Shoulder">
        <joint type="S_EULER_XYZ" q_initial="0 0 0" q_min="-1 -1 -1" q_max="1 1 1"/>
        <physical>
          <mass>2.0</mass>
          <com_location>0 0 0.5</com_location>
          <end_location>0 0 1</end_location>
          <inertia ref="joint">
            <Ixx>0.6</Ixx>
            <Iyy>0.6</Iyy>
            <Izz>0.1</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>1</num>
          <location>0 0 0.2</location>
        </parent>
      </link_rigid>
      <link_rigid num="12" name="Gantry">
        <joint type="T_XYZ" q_initial="0 0 0" q_min="-1 -1 -1" q_max="1 1 1"/>
        <physical>
          <mass>0.5</mass>
          <com_location>0 0 0.05</com_location>
          <end_location>0 0 0.1</end_location>
          <inertia ref="com">
            <Ixx>0.01</Ixx>
            <Iyy>0.01</Iyy>
            <Izz>0.01</Izz>
            <Ixy>0</Ixy>
            <Ixz>0</Ixz>
            <Iyz>0</Iyz>
          </inertia>
        </physical>
        <parent>
          <num>11</num>
          <location>0 0 1</location>
        </parent>
      </link_rigid>
      <link_rigid num="13" name="Wrist">
        <joint type="UNIVERSAL_XY" q_initial="0 0" q_min="-1 -1" q_max="1 1"/>
        <physical>
          <mass>0.2</mass>
          <com_location>0 0 0.02</com_location>
          <end_location>0 0 0.04</end_location>
          <inertia ref="com">
            <Ixx>0.001</Ixx>
            <Iyy>0.002</Iyy>
            <Izz>0.003</Izz>
          </inertia>
        </physical>
        <parent>
          <num>12</num>
          <location>0 0 0.1</location>
        </parent>
      </link_rigid>
    </links>
</bodies_system>
