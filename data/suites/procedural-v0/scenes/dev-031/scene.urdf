<?xml version="1.0"?>
<!-- scenebench scene dev-031 (mixed-v0, seed 10031, hash ad235eb3cbf61af6) -->
<robot name="scene_dev-031">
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
    <visual name="wall_004"><origin xyz="4.823928 3.772802 0.25" rpy="0 0 0"/><geometry><box size="0.1 7.345603 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.823928 3.772802 0.25" rpy="0 0 0"/><geometry><box size="0.1 7.345603 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.823928 9.172802 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.454397 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.823928 9.172802 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.454397 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="0.982816 8.536701 0.25" rpy="0 0 0"/><geometry><box size="0.438186 0.878534 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="0.982816 8.536701 0.25" rpy="0 0 0"/><geometry><box size="0.438186 0.878534 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="8.420686 9.064355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.231148" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="8.420686 9.064355 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.231148" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="1.98924 7.312944 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.2482" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="1.98924 7.312944 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.2482" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="2.656184 3.241804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240892" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="2.656184 3.241804 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.240892" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="9.163137 3.252294 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048064" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="9.163137 3.252294 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.048064" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.079253 1.396691 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04511" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.079253 1.396691 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.04511" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="5.915218 9.258241 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073683" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="5.915218 9.258241 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.073683" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="7.118123 7.369008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060023" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="7.118123 7.369008 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.060023" length="0.5"/></geometry></collision>
  </link>
</robot>
