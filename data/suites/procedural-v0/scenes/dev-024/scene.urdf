<?xml version="1.0"?>
<!-- scenebench scene dev-024 (open-v0, seed 10024, hash b55865cc65af9592) -->
<robot name="scene_dev-024">
  <material name="wall"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="box"><color rgba="0.8 0.55 0.3 1"/></material>
  <material name="cylinder"><color rgba="0.3 0.55 0.8 1"/></material>
  <material name="post"><color rgba="0.85 0.2 0.2 1"/></material>
  <material name="polygon"><color rgba="0.4 0.7 0.4 1"/></material>
  <link name="obstacles">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <visual name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="box_004"><origin xyz="4.847867 3.394967 0.25" rpy="0 0 2.683733"/><geometry><box size="0.986112 0.454549 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="4.847867 3.394967 0.25" rpy="0 0 2.683733"/><geometry><box size="0.986112 0.454549 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.792228 4.440451 0.25" rpy="0 0 1.121878"/><geometry><box size="0.837831 0.519127 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.792228 4.440451 0.25" rpy="0 0 1.121878"/><geometry><box size="0.837831 0.519127 0.5"/></geometry></collision>
  </link>
</robot>
