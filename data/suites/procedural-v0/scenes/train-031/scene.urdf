<?xml version="1.0"?>
<!-- scenebench scene train-031 (mixed-v0, seed 31, hash 2315f2cb02750c7b) -->
<robot name="scene_train-031">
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
    <visual name="wall_004"><origin xyz="2.97365 3.728974 0.25" rpy="0 0 0"/><geometry><box size="5.7473 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="2.97365 3.728974 0.25" rpy="0 0 0"/><geometry><box size="5.7473 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="8.37365 3.728974 0.25" rpy="0 0 0"/><geometry><box size="3.0527 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="8.37365 3.728974 0.25" rpy="0 0 0"/><geometry><box size="3.0527 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="1.561037 8.840377 0.25" rpy="0 0 0"/><geometry><box size="0.435441 0.815382 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="1.561037 8.840377 0.25" rpy="0 0 0"/><geometry><box size="0.435441 0.815382 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="6.162153 7.306001 0.25" rpy="0 0 0"/><geometry><box size="0.977049 0.98627 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="6.162153 7.306001 0.25" rpy="0 0 0"/><geometry><box size="0.977049 0.98627 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="4.754492 2.693051 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.28499" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="4.754492 2.693051 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.28499" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.211504 2.574789 0.25" rpy="0 0 0"/><geometry><box size="0.767744 0.484737 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.211504 2.574789 0.25" rpy="0 0 0"/><geometry><box size="0.767744 0.484737 0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="3.630806 6.654602 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044886" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="3.630806 6.654602 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044886" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="9.059313 5.000101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064723" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="9.059313 5.000101 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064723" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="4.751992 7.727823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069291" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="4.751992 7.727823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069291" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.34569 7.566161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03789" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.34569 7.566161 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03789" length="0.5"/></geometry></collision>
  </link>
</robot>
