<?xml version="1.0"?>
<!-- scenebench scene train-075 (rooms-v0, seed 75, hash 95739240316dfca9) -->
<robot name="scene_train-075">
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
    <visual name="wall_004"><origin xyz="4.578539 0.843142 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.486284 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.578539 0.843142 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.486284 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.578539 6.243142 0.25" rpy="0 0 0"/><geometry><box size="0.1 7.313716 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.578539 6.243142 0.25" rpy="0 0 0"/><geometry><box size="0.1 7.313716 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="8.149951 8.364166 0.25" rpy="0 0 0"/><geometry><box size="0.89165 0.896249 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="8.149951 8.364166 0.25" rpy="0 0 0"/><geometry><box size="0.89165 0.896249 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="1.728194 7.828253 0.25" rpy="0 0 0"/><geometry><box size="0.801564 0.405871 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="1.728194 7.828253 0.25" rpy="0 0 0"/><geometry><box size="0.801564 0.405871 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="2.605728 1.436886 0.25" rpy="0 0 0"/><geometry><box size="0.57717 0.582243 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="2.605728 1.436886 0.25" rpy="0 0 0"/><geometry><box size="0.57717 0.582243 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.541505 3.59874 0.25" rpy="0 0 0"/><geometry><box size="0.575985 0.778481 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.541505 3.59874 0.25" rpy="0 0 0"/><geometry><box size="0.575985 0.778481 0.5"/></geometry></collision>
  </link>
</robot>
