<?xml version="1.0" encoding="utf-8"?>
<!-- trispace test fixture: every operational-space kind trispace reads. -->
<operational_spaces default_operational_set="all">
  <operational_set id="all">
    <position marker_id="1" name="Tip XZ">
      <link>4</link>
      <offset>0.1 0.0 0.0</offset>
      <axes active_axes="xz"/>
    </position>
    <orientation_euler_xyz marker_id="2" name="platform attitude">
      <link>1</link>
      <axes active_axes="abg"/>
    </orientation_euler_xyz>
    <pose_euler_xyz marker_id="3" name="wrist pose">
      <link>13</link>
      <offset>0.0 0.0 0.04</offset>
      <axes active_axes="xyzabg"/>
    </pose_euler_xyz>
  </operational_set>
  <operational_set id="pose_yz">
    <pose_euler_xyz name="carriage">
      <link>9</link>
      <offset>0.0 0.0 0.1</offset>
      <axes active_axes="yzabg"/>
    </pose_euler_xyz>
  </operational_set>
  <operational_set id="reduced_poses">
    <pose_euler_xyz name="angles only">
      <link>9</link>
      <axes active_axes="abg"/>
    </pose_euler_xyz>
    <pose_euler_xyz name="point only">
      <link>9</link>
      <offset>0.0 0.1 0.0</offset>
      <axes active_axes="xy"/>
    </pose_euler_xyz>
    <position name="defaults">
      <link>2</link>
    </position>
  </operational_set>
</operational_spaces>
