<?xml version="1.0"?>
<!-- scenebench scene train-015 (mixed-v0, seed 15, hash b164b084c5d35764) -->
<robot name="scene_train-015">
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
    <visual name="wall_004"><origin xyz="1.693186 5.928502 0.25" rpy="0 0 0"/><geometry><box size="3.186373 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="1.693186 5.928502 0.25" rpy="0 0 0"/><geometry><box size="3.186373 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="7.093186 5.928502 0.25" rpy="0 0 0"/><geometry><box size="5.613627 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="7.093186 5.928502 0.25" rpy="0 0 0"/><geometry><box size="5.613627 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.694457 8.583014 0.25" rpy="0 0 1.752711"/><geometry><box size="0.646899 0.446768 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.694457 8.583014 0.25" rpy="0 0 1.752711"/><geometry><box size="0.646899 0.446768 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="6.695028 7.262158 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.190923" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="6.695028 7.262158 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.190923" length="0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="5.797134 4.599064 0.25" rpy="0 0 0"/><geometry><box size="0.313512 0.447333 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="5.797134 4.599064 0.25" rpy="0 0 0"/><geometry><box size="0.313512 0.447333 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.98366 4.494336 0.25" rpy="0 0 0"/><geometry><box size="0.931558 0.779765 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.98366 4.494336 0.25" rpy="0 0 0"/><geometry><box size="0.931558 0.779765 0.5"/></geometry></collision>
    <visual name="cylinder_013"><origin xyz="2.451409 7.243919 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.286094" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_013"><origin xyz="2.451409 7.243919 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.286094" length="0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="9.002237 1.608141 0.25" rpy="0 0 0"/><geometry><box size="0.672657 0.897305 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="9.002237 1.608141 0.25" rpy="0 0 0"/><geometry><box size="0.672657 0.897305 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="4.25437 8.616017 0.25" rpy="0 0 0"/><geometry><box size="0.438771 0.531222 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="4.25437 8.616017 0.25" rpy="0 0 0"/><geometry><box size="0.438771 0.531222 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="4.361751 4.603136 0.25" rpy="0 0 0"/><geometry><box size="0.589557 0.822808 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="4.361751 4.603136 0.25" rpy="0 0 0"/><geometry><box size="0.589557 0.822808 0.5"/></geometry></collision>
    <visual name="post_017"><origin xyz="1.821793 9.327504 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037658" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_017"><origin xyz="1.821793 9.327504 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.037658" length="0.5"/></geometry></collision>
    <visual name="post_018"><origin xyz="5.895111 9.223317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042423" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_018"><origin xyz="5.895111 9.223317 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.042423" length="0.5"/></geometry></collision>
    <visual name="post_019"><origin xyz="8.336608 7.858553 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055777" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_019"><origin xyz="8.336608 7.858553 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.055777" length="0.5"/></geometry></collision>
    <visual name="post_020"><origin xyz="1.600153 7.908913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049679" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_020"><origin xyz="1.600153 7.908913 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.049679" length="0.5"/></geometry></collision>
    <visual name="post_021"><origin xyz="1.14984 4.081697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031221" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_021"><origin xyz="1.14984 4.081697 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.031221" length="0.5"/></geometry></collision>
    <visual name="post_022"><origin xyz="3.225096 1.864357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063053" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_022"><origin xyz="3.225096 1.864357 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.063053" length="0.5"/></geometry></collision>
    <visual name="post_023"><origin xyz="3.950089 2.013935 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029751" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_023"><origin xyz="3.950089 2.013935 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029751" length="0.5"/></geometry></collision>
    <visual name="post_024"><origin xyz="1.716074 4.295418 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038265" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_024"><origin xyz="1.716074 4.295418 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.038265" length="0.5"/></geometry></collision>
  </link>
</robot>
