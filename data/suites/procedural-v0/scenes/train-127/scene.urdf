<?xml version="1.0"?>
<!-- scenebench scene train-127 (mixed-v0, seed 127, hash ab6b367ac9e64c0b) -->
<robot name="scene_train-127">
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
    <visual name="wall_004"><origin xyz="4.14632 1.517397 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.834793 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.14632 1.517397 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.834793 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.14632 6.917397 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.965207 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.14632 6.917397 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.965207 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="cylinder_009"><origin xyz="0.782637 2.407412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172065" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_009"><origin xyz="0.782637 2.407412 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.172065" length="0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="6.303774 4.393724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.271897" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="6.303774 4.393724 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.271897" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="1.545394 3.656997 0.25" rpy="0 0 0"/><geometry><box size="0.772598 0.304282 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="1.545394 3.656997 0.25" rpy="0 0 0"/><geometry><box size="0.772598 0.304282 0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="5.944739 7.470218 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268303" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="5.944739 7.470218 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.268303" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="1.490045 1.028931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046235" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="1.490045 1.028931 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.046235" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="7.310717 2.675304 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05819" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="7.310717 2.675304 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.05819" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="2.481538 6.683888 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034766" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="2.481538 6.683888 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.034766" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="2.592673 7.690393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056655" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="2.592673 7.690393 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056655" length="0.5"/></geometry></collision>
  </link>
</robot>
