<?xml version="1.0"?>
<!-- scenebench scene train-103 (mixed-v0, seed 103, hash dbf40d883c289af9) -->
<robot name="scene_train-103">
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
    <visual name="wall_004"><origin xyz="4.189496 1.059838 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.919676 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.189496 1.059838 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.919676 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.189496 6.459838 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.880324 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.189496 6.459838 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.880324 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.636486 1.06453 0.25" rpy="0 0 0"/><geometry><box size="0.9159 0.543609 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.636486 1.06453 0.25" rpy="0 0 0"/><geometry><box size="0.9159 0.543609 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="6.055496 5.410699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.332864" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="6.055496 5.410699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.332864" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="2.582705 6.654847 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350876" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="2.582705 6.654847 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350876" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="1.959197 8.944042 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.3897" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="1.959197 8.944042 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.3897" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="1.67563 5.909954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05071" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="1.67563 5.909954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05071" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="6.882702 1.529054 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043866" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="6.882702 1.529054 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.043866" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="5.808623 7.924148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054171" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="5.808623 7.924148 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054171" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="6.704666 2.659311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045767" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="6.704666 2.659311 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045767" length="0.5"/></geometry></collision>
  </link>
</robot>
