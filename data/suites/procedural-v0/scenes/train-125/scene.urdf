<?xml version="1.0"?>
<!-- scenebench scene train-125 (maze-v0, seed 125, hash 8eb6f26ff5b6ea2c) -->
<robot name="scene_train-125">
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
    <visual name="wall_004"><origin xyz="2.525 3.7625 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="2.525 3.7625 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5 7.475 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.05 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5 7.475 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.05 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="7.475 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.05 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="7.475 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.05 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="7.475 2.525 0.25" rpy="0 0 0"/><geometry><box size="5.05 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="7.475 2.525 0.25" rpy="0 0 0"/><geometry><box size="5.05 0.1 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="3.7625 7.475 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="3.7625 7.475 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
  </link>
</robot>
