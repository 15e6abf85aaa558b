<?xml version="1.0"?>
<!-- scenebench scene test-007 (mixed-v0, seed 20007, hash dced7b60590ea69f) -->
<robot name="scene_test-007">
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
    <visual name="wall_004"><origin xyz="4.194246 4.152331 0.25" rpy="0 0 0"/><geometry><box size="8.188493 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.194246 4.152331 0.25" rpy="0 0 0"/><geometry><box size="8.188493 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="9.594246 4.152331 0.25" rpy="0 0 0"/><geometry><box size="0.611507 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="9.594246 4.152331 0.25" rpy="0 0 0"/><geometry><box size="0.611507 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.279074 2.450892 0.25" rpy="0 0 0"/><geometry><box size="0.533779 0.427477 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.279074 2.450892 0.25" rpy="0 0 0"/><geometry><box size="0.533779 0.427477 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="4.724946 8.60054 0.25" rpy="0 0 0"/><geometry><box size="0.610112 0.42932 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="4.724946 8.60054 0.25" rpy="0 0 0"/><geometry><box size="0.610112 0.42932 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="5.524863 3.307738 0.25" rpy="0 0 0"/><geometry><box size="0.593609 0.46521 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="5.524863 3.307738 0.25" rpy="0 0 0"/><geometry><box size="0.593609 0.46521 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="5.622655 5.311456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.162728" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="5.622655 5.311456 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.162728" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="6.518996 7.506932 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069375" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="6.518996 7.506932 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.069375" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.504803 5.086984 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059963" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.504803 5.086984 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.059963" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.108829 0.773641 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02598" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.108829 0.773641 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.02598" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="0.751624 3.303025 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029422" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="0.751624 3.303025 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029422" length="0.5"/></geometry></collision>
  </link>
</robot>
