<?xml version="1.0"?>
<!-- scenebench scene train-149 (maze-v0, seed 149, hash 198344b2bf361419) -->
<robot name="scene_train-149">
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
    <visual name="wall_004"><origin xyz="2.525 6.2375 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="2.525 6.2375 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5 3.7625 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5 3.7625 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="7.475 6.2375 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="7.475 6.2375 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.575 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.7625 2.525 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.7625 2.525 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="8.7125 2.525 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="8.7125 2.525 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="1.2875 5 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="1.2875 5 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.2375 5 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.2375 5 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="3.7625 7.475 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="3.7625 7.475 0.25" rpy="0 0 0"/><geometry><box size="2.575 0.1 0.5"/></geometry></collision>
  </link>
</robot>
