<?xml version="1.0"?>
<!-- scenebench scene train-027 (rooms-v0, seed 27, hash ff0075d8c907114c) -->
<robot name="scene_train-027">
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
    <visual name="wall_004"><origin xyz="5.290672 1.51802 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.83604 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.290672 1.51802 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.83604 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.290672 6.91802 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.96396 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.290672 6.91802 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.96396 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="8.531802 8.989287 0.25" rpy="0 0 0"/><geometry><box size="0.542062 0.40909 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="8.531802 8.989287 0.25" rpy="0 0 0"/><geometry><box size="0.542062 0.40909 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.484813 2.729753 0.25" rpy="0 0 0"/><geometry><box size="0.481049 0.513119 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.484813 2.729753 0.25" rpy="0 0 0"/><geometry><box size="0.481049 0.513119 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6.44126 8.872573 0.25" rpy="0 0 0"/><geometry><box size="0.773653 0.570504 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6.44126 8.872573 0.25" rpy="0 0 0"/><geometry><box size="0.773653 0.570504 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.649697 5.991828 0.25" rpy="0 0 0"/><geometry><box size="0.317591 0.506948 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.649697 5.991828 0.25" rpy="0 0 0"/><geometry><box size="0.317591 0.506948 0.5"/></geometry></collision>
  </link>
</robot>
