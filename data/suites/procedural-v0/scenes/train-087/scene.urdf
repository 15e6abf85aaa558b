<?xml version="1.0"?>
<!-- scenebench scene train-087 (mixed-v0, seed 87, hash 6291af1d31a85a22) -->
<robot name="scene_train-087">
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
    <visual name="wall_004"><origin xyz="1.022329 5.833606 0.25" rpy="0 0 0"/><geometry><box size="1.844658 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.022329 5.833606 0.25" rpy="0 0 0"/><geometry><box size="1.844658 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.422329 5.833606 0.25" rpy="0 0 0"/><geometry><box size="6.955342 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.422329 5.833606 0.25" rpy="0 0 0"/><geometry><box size="6.955342 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.629635 3.119288 0.25" rpy="0 0 0"/><geometry><box size="0.7941 0.430645 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.629635 3.119288 0.25" rpy="0 0 0"/><geometry><box size="0.7941 0.430645 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="6.2176 1.342311 0.25" rpy="0 0 1.687387"/><geometry><box size="0.396905 0.376945 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="6.2176 1.342311 0.25" rpy="0 0 1.687387"/><geometry><box size="0.396905 0.376945 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="1.782842 4.652046 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.383452" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="1.782842 4.652046 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.383452" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="3.620824 1.451699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.327791" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="3.620824 1.451699 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.327791" length="0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="2.109706 7.233604 0.25" rpy="0 0 1.779161"/><geometry><box size="0.820109 0.801541 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="2.109706 7.233604 0.25" rpy="0 0 1.779161"/><geometry><box size="0.820109 0.801541 0.5"/></geometry></collision>
    <visual name="cylinder_014"><origin xyz="2.646212 2.976938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244269" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_014"><origin xyz="2.646212 2.976938 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.244269" length="0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="6.012162 4.292811 0.25" rpy="0 0 0"/><geometry><box size="0.408885 0.810787 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="6.012162 4.292811 0.25" rpy="0 0 0"/><geometry><box size="0.408885 0.810787 0.5"/></geometry></collision>
    <visual name="cylinder_016"><origin xyz="7.7309 4.384138 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.323875" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_016"><origin xyz="7.7309 4.384138 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.323875" length="0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="4.391691 3.457531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058545" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="4.391691 3.457531 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.058545" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="5.634385 8.527447 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033141" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="5.634385 8.527447 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.033141" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="1.363255 3.704197 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037851" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="1.363255 3.704197 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037851" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="4.353552 8.131661 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041939" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="4.353552 8.131661 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.041939" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.879033 8.166927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0271" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.879033 8.166927 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.0271" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="0.71049 4.99055 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07115" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="0.71049 4.99055 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.07115" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="8.792217 8.277345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03516" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="8.792217 8.277345 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.03516" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="8.884814 1.843297 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056694" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="8.884814 1.843297 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.056694" length="0.5"/></geometry></collision>
  </link>
</robot>
