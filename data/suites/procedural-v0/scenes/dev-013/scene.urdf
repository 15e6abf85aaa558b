<?xml version="1.0"?>
<!-- scenebench scene dev-013 (maze-v0, seed 10013, hash 3b501213cac46022) -->
<robot name="scene_dev-013">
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
    <visual name="wall_004"><origin xyz="1.7 2.525 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.7 2.525 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="1.7 7.475 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="1.7 7.475 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="3.35 4.175 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="3.35 4.175 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="3.35 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="3.35 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="5 2.525 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="5 2.525 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="5 7.475 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="5 7.475 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.65 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.65 0.875 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="6.65 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="6.65 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.75 0.5"/></geometry></collision>
    <visual name="wall_012"><origin xyz="8.3 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.7 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_012"><origin xyz="8.3 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.7 0.5"/></geometry></collision>
    <visual name="wall_013"><origin xyz="2.525 1.7 0.25" rpy="0 0 0"/><geometry><box size="1.75 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_013"><origin xyz="2.525 1.7 0.25" rpy="0 0 0"/><geometry><box size="1.75 0.1 0.5"/></geometry></collision>
    <visual name="wall_014"><origin xyz="5.825 1.7 0.25" rpy="0 0 0"/><geometry><box size="1.75 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_014"><origin xyz="5.825 1.7 0.25" rpy="0 0 0"/><geometry><box size="1.75 0.1 0.5"/></geometry></collision>
    <visual name="wall_015"><origin xyz="3.35 3.35 0.25" rpy="0 0 0"/><geometry><box size="3.4 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_015"><origin xyz="3.35 3.35 0.25" rpy="0 0 0"/><geometry><box size="3.4 0.1 0.5"/></geometry></collision>
    <visual name="wall_016"><origin xyz="0.875 5 0.25" rpy="0 0 0"/><geometry><box size="1.75 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_016"><origin xyz="0.875 5 0.25" rpy="0 0 0"/><geometry><box size="1.75 0.1 0.5"/></geometry></collision>
    <visual name="wall_017"><origin xyz="5 5 0.25" rpy="0 0 0"/><geometry><box size="3.4 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_017"><origin xyz="5 5 0.25" rpy="0 0 0"/><geometry><box size="3.4 0.1 0.5"/></geometry></collision>
    <visual name="wall_018"><origin xyz="5 6.65 0.25" rpy="0 0 0"/><geometry><box size="6.7 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_018"><origin xyz="5 6.65 0.25" rpy="0 0 0"/><geometry><box size="6.7 0.1 0.5"/></geometry></collision>
  </link>
</robot>
