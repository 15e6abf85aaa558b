<?xml version="1.0"?>
<!-- scenebench scene train-175 (mixed-v0, seed 175, hash 3873d9a0b563a340) -->
<robot name="scene_train-175">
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
    <visual name="wall_004"><origin xyz="0.640096 5.077457 0.25" rpy="0 0 0"/><geometry><box size="1.080192 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="0.640096 5.077457 0.25" rpy="0 0 0"/><geometry><box size="1.080192 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.040096 5.077457 0.25" rpy="0 0 0"/><geometry><box size="7.719808 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.040096 5.077457 0.25" rpy="0 0 0"/><geometry><box size="7.719808 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="1.84305 0.932279 0.25" rpy="0 0 1.097934"/><geometry><box size="0.360749 0.439236 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="1.84305 0.932279 0.25" rpy="0 0 1.097934"/><geometry><box size="0.360749 0.439236 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="5.631789 5.963943 0.25" rpy="0 0 0"/><geometry><box size="0.566821 0.482458 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="5.631789 5.963943 0.25" rpy="0 0 0"/><geometry><box size="0.566821 0.482458 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="4.73632 1.362853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.177129" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="4.73632 1.362853 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.177129" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="4.449595 7.095317 0.25" rpy="0 0 0"/><geometry><box size="0.851647 0.797764 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="4.449595 7.095317 0.25" rpy="0 0 0"/><geometry><box size="0.851647 0.797764 0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="5.936497 9.288437 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041825" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="5.936497 9.288437 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041825" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="8.318428 6.238115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039221" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="8.318428 6.238115 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.039221" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="5.045039 3.747893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03308" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="5.045039 3.747893 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03308" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="4.451234 4.430372 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034968" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="4.451234 4.430372 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034968" length="0.5"/></geometry></collision>
  </link>
</robot>
