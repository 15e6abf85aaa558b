<?xml version="1.0"?>
<!-- scenebench scene train-056 (open-v0, seed 56, hash 1247ae1eec62db3b) -->
<robot name="scene_train-056">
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
    <visual name="box_004"><origin xyz="7.201121 5.433279 0.25" rpy="0 0 3.081277"/><geometry><box size="0.808288 0.311832 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="7.201121 5.433279 0.25" rpy="0 0 3.081277"/><geometry><box size="0.808288 0.311832 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="5.872202 2.658051 0.25" rpy="0 0 1.128685"/><geometry><box size="0.464934 0.724642 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="5.872202 2.658051 0.25" rpy="0 0 1.128685"/><geometry><box size="0.464934 0.724642 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.904239 7.120854 0.25" rpy="0 0 0.624845"/><geometry><box size="0.988318 0.545508 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.904239 7.120854 0.25" rpy="0 0 0.624845"/><geometry><box size="0.988318 0.545508 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="8.276076 8.14524 0.25" rpy="0 0 2.382238"/><geometry><box size="0.802462 0.584748 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="8.276076 8.14524 0.25" rpy="0 0 2.382238"/><geometry><box size="0.802462 0.584748 0.5"/></geometry></collision>
  </link>
</robot>
