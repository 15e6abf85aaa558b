<?xml version="1.0"?>
<!-- scenebench scene train-198 (cellular-v0, seed 198, hash e2d9e1f6395af443) -->
<robot name="scene_train-198">
  <material name="wall"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="box"><color rgba="0.8 0.55 0.3 1"/></material>
  <material name="cylinder"><color rgba="0.3 0.55 0.8 1"/></material>
  <material name="post"><color rgba="0.85 0.2 0.2 1"/></material>
  <material name="polygon"><color rgba="0.4 0.7 0.4 1"/></material>
  <link name="obstacles" concave="yes">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <visual name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="box_004"><origin xyz="5.625 9.375 0.25" rpy="0 0 0"/><geometry><box size="0.75 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="5.625 9.375 0.25" rpy="0 0 0"/><geometry><box size="0.75 0.25 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.75 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.75 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.125 8.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.125 8.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.875 8.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.875 8.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.25 5.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.25 5.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.125 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.125 5.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="6.5 3.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="6.5 3.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.75 3.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.75 3.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.875 3.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.875 3.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
  </link>
</robot>
