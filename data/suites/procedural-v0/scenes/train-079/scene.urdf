<?xml version="1.0"?>
<!-- scenebench scene train-079 (mixed-v0, seed 79, hash 9025b74fdb4fd84f) -->
<robot name="scene_train-079">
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
    <visual name="wall_004"><origin xyz="3.950017 3.74057 0.25" rpy="0 0 0"/><geometry><box size="7.700035 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.950017 3.74057 0.25" rpy="0 0 0"/><geometry><box size="7.700035 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="9.350017 3.74057 0.25" rpy="0 0 0"/><geometry><box size="1.099965 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="9.350017 3.74057 0.25" rpy="0 0 0"/><geometry><box size="1.099965 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="7.200549 7.069316 0.25" rpy="0 0 0"/><geometry><box size="0.502505 0.878424 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="7.200549 7.069316 0.25" rpy="0 0 0"/><geometry><box size="0.502505 0.878424 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="4.477298 8.820695 0.25" rpy="0 0 0"/><geometry><box size="0.443149 0.551405 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="4.477298 8.820695 0.25" rpy="0 0 0"/><geometry><box size="0.443149 0.551405 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="4.686786 5.403417 0.25" rpy="0 0 2.066656"/><geometry><box size="0.459706 0.957327 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="4.686786 5.403417 0.25" rpy="0 0 2.066656"/><geometry><box size="0.459706 0.957327 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="1.075863 5.019953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219678" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="1.075863 5.019953 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.219678" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="7.08306 1.684606 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054279" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="7.08306 1.684606 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054279" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="7.560303 8.345389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059447" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="7.560303 8.345389 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059447" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="4.326027 7.071879 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052792" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="4.326027 7.071879 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.052792" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="9.124379 7.641887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06184" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="9.124379 7.641887 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.06184" length="0.5"/></geometry></collision>
  </link>
</robot>
