<?xml version="1.0"?>
<!-- scenebench scene train-123 (rooms-v0, seed 123, hash e84110d2f906697c) -->
<robot name="scene_train-123">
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
    <visual name="wall_004"><origin xyz="5.268057 0.426048 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.652097 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.268057 0.426048 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.652097 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.268057 5.826048 0.25" rpy="0 0 0"/><geometry><box size="0.1 8.147903 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.268057 5.826048 0.25" rpy="0 0 0"/><geometry><box size="0.1 8.147903 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.823878 8.058526 0.25" rpy="0 0 0"/><geometry><box size="0.432216 0.410623 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.823878 8.058526 0.25" rpy="0 0 0"/><geometry><box size="0.432216 0.410623 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="8.133595 8.820948 0.25" rpy="0 0 0"/><geometry><box size="0.854007 0.465945 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="8.133595 8.820948 0.25" rpy="0 0 0"/><geometry><box size="0.854007 0.465945 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.177568 2.194877 0.25" rpy="0 0 0"/><geometry><box size="0.607782 0.446979 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.177568 2.194877 0.25" rpy="0 0 0"/><geometry><box size="0.607782 0.446979 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.369245 1.725859 0.25" rpy="0 0 0"/><geometry><box size="0.779475 0.610899 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.369245 1.725859 0.25" rpy="0 0 0"/><geometry><box size="0.779475 0.610899 0.5"/></geometry></collision>
  </link>
</robot>
