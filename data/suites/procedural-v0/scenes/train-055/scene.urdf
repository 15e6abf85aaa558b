<?xml version="1.0"?>
<!-- scenebench scene train-055 (mixed-v0, seed 55, hash 4d4c1b0add464405) -->
<robot name="scene_train-055">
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
    <visual name="wall_004"><origin xyz="1.201611 6.089698 0.25" rpy="0 0 0"/><geometry><box size="2.203223 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.201611 6.089698 0.25" rpy="0 0 0"/><geometry><box size="2.203223 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.601611 6.089698 0.25" rpy="0 0 0"/><geometry><box size="6.596777 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.601611 6.089698 0.25" rpy="0 0 0"/><geometry><box size="6.596777 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.073857 6.969366 0.25" rpy="0 0 0"/><geometry><box size="0.806721 0.648667 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.073857 6.969366 0.25" rpy="0 0 0"/><geometry><box size="0.806721 0.648667 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="1.269194 8.97352 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193868" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="1.269194 8.97352 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.193868" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="8.13887 1.176512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158418" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="8.13887 1.176512 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.158418" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.41946 2.10946 0.25" rpy="0 0 0"/><geometry><box size="0.853146 0.325039 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.41946 2.10946 0.25" rpy="0 0 0"/><geometry><box size="0.853146 0.325039 0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="1.375019 1.959273 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027305" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="1.375019 1.959273 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027305" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="2.141189 3.501985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054895" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="2.141189 3.501985 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054895" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="1.904403 2.732968 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03394" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="1.904403 2.732968 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03394" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="0.727625 4.703571 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053831" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="0.727625 4.703571 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.053831" length="0.5"/></geometry></collision>
  </link>
</robot>
