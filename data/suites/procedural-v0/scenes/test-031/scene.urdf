<?xml version="1.0"?>
<!-- scenebench scene test-031 (mixed-v0, seed 20031, hash a02a0ceaedc2ae18) -->
<robot name="scene_test-031">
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
    <visual name="wall_004"><origin xyz="3.415273 5.538494 0.25" rpy="0 0 0"/><geometry><box size="6.630547 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="3.415273 5.538494 0.25" rpy="0 0 0"/><geometry><box size="6.630547 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="8.815273 5.538494 0.25" rpy="0 0 0"/><geometry><box size="2.169453 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="8.815273 5.538494 0.25" rpy="0 0 0"/><geometry><box size="2.169453 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.626185 2.036938 0.25" rpy="0 0 1.663906"/><geometry><box size="0.300529 0.681794 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.626185 2.036938 0.25" rpy="0 0 1.663906"/><geometry><box size="0.300529 0.681794 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="6.198627 3.063954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170897" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="6.198627 3.063954 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.170897" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.815518 7.339809 0.25" rpy="0 0 0"/><geometry><box size="0.948432 0.306484 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.815518 7.339809 0.25" rpy="0 0 0"/><geometry><box size="0.948432 0.306484 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="5.105734 3.106267 0.25" rpy="0 0 0"/><geometry><box size="0.594468 0.343243 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="5.105734 3.106267 0.25" rpy="0 0 0"/><geometry><box size="0.594468 0.343243 0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="3.624415 4.392126 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07087" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="3.624415 4.392126 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07087" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="8.423545 7.727575 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037852" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="8.423545 7.727575 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037852" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="0.802987 6.743328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071503" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="0.802987 6.743328 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071503" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="7.383192 4.032225 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055089" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="7.383192 4.032225 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055089" length="0.5"/></geometry></collision>
  </link>
</robot>
