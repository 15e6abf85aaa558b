<?xml version="1.0"?>
<!-- scenebench scene dev-007 (mixed-v0, seed 10007, hash 20895c2fc8778e62) -->
<robot name="scene_dev-007">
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
    <visual name="wall_004"><origin xyz="1.856708 3.682873 0.25" rpy="0 0 0"/><geometry><box size="3.513417 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.856708 3.682873 0.25" rpy="0 0 0"/><geometry><box size="3.513417 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="7.256708 3.682873 0.25" rpy="0 0 0"/><geometry><box size="5.286583 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="7.256708 3.682873 0.25" rpy="0 0 0"/><geometry><box size="5.286583 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.385757 7.974913 0.25" rpy="0 0 0"/><geometry><box size="0.773812 0.756403 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.385757 7.974913 0.25" rpy="0 0 0"/><geometry><box size="0.773812 0.756403 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="6.222178 6.177158 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350068" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="6.222178 6.177158 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.350068" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="8.548228 7.520044 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.276651" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="8.548228 7.520044 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.276651" length="0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="3.828135 8.728315 0.25" rpy="0 0 0"/><geometry><box size="0.509269 0.868251 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="3.828135 8.728315 0.25" rpy="0 0 0"/><geometry><box size="0.509269 0.868251 0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="4.87536 9.313577 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062147" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="4.87536 9.313577 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.062147" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.437097 8.992823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061902" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.437097 8.992823 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.061902" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="8.650814 2.34834 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042437" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="8.650814 2.34834 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042437" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="1.353623 1.14346 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045636" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="1.353623 1.14346 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045636" length="0.5"/></geometry></collision>
  </link>
</robot>
