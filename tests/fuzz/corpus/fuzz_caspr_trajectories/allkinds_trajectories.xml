<?xml version="1.0" encoding="utf-8"?>
<!-- trispace test fixture: absolute and relative operational quintic splines, omitted
     derivatives, and kinds trispace skips (joint trajectories, linear splines). -->
<trajectories>
  <joint_trajectories>
    <quintic_spline_trajectory id="joint_move" time_definition="relative" time_step="0.01">
      <points>
        <point>
          <q>0 0</q>
        </point>
        <point time="1">
          <q>1 1</q>
        </point>
      </points>
    </quintic_spline_trajectory>
  </joint_trajectories>
  <operational_trajectories>
    <quintic_spline_trajectory id="absolute_move" time_step="0.005" time_definition="absolute">
      <points>
        <point>
          <y>0.1 0.2 0.3</y>
          <y_dot>0.0 0.0 0.0</y_dot>
          <y_ddot>0.0 0.0 0.0</y_ddot>
        </point>
        <point time="1.5">
          <y>0.2 0.3 0.4</y>
          <y_dot>0.1 0.0 -0.1</y_dot>
          <y_ddot>0.0 0.5 0.0</y_ddot>
        </point>
        <point time="4">
          <y>0.3 0.4 0.5</y>
          <y_dot>0.0 0.0 0.0</y_dot>
          <y_ddot>0.0 0.0 0.0</y_ddot>
        </point>
      </points>
    </quintic_spline_trajectory>
    <linear_spline_trajectory id="lines" time_step="0.01" time_definition="relative">
      <points>
        <point>
          <y>0 0 0</y>
        </point>
        <point time="1">
          <y>1 1 1</y>
        </point>
      </points>
    </linear_spline_trajectory>
    <quintic_spline_trajectory id="relative_move" time_step="0.01" time_definition="relative">
      <points>
        <point>
          <y>1 2 3</y>
        </point>
        <point time="2.0">
          <y>1 2 4</y>
          <y_dot>0.5 0 0</y_dot>
        </point>
        <point time="0.5">
          <y>1 3 4</y>
          <y_ddot>0 0 1</y_ddot>
        </point>
      </points>
    </quintic_spline_trajectory>
  </operational_trajectories>
</trajectories>
