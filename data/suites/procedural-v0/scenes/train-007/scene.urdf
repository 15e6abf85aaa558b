<?xml version="1.0"?>
<!-- scenebench scene train-007 (mixed-v0, seed 7, hash 81ddf5f6ebf44bd7) -->
<robot name="scene_train-007">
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
    <visual name="wall_004"><origin xyz="3.375174 6.167809 0.25" rpy="0 0 0"/><geometry><box size="6.550348 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.375174 6.167809 0.25" rpy="0 0 0"/><geometry><box size="6.550348 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="8.775174 6.167809 0.25" rpy="0 0 0"/><geometry><box size="2.249652 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="8.775174 6.167809 0.25" rpy="0 0 0"/><geometry><box size="2.249652 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="5.683248 1.525508 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.381976" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="5.683248 1.525508 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.381976" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="4.127362 2.446994 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369055" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="4.127362 2.446994 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.369055" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="7.599424 9.009957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.383355" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="7.599424 9.009957 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.383355" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.258927 7.871632 0.25" rpy="0 0 0"/><geometry><box size="0.458496 0.438965 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.258927 7.871632 0.25" rpy="0 0 0"/><geometry><box size="0.458496 0.438965 0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="8.886097 7.379121 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054033" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="8.886097 7.379121 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.054033" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="9.143044 0.77341 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0465" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="9.143044 0.77341 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0465" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.1865 9.071551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067008" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.1865 9.071551 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.067008" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="4.132865 7.587495 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065761" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="4.132865 7.587495 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.065761" length="0.5"/></geometry></collision>
  </link>
</robot>
