<?xml version="1.0"?>
<!-- scenebench scene train-199 (mixed-v0, seed 199, hash a3d4dee389980b3a) -->
<robot name="scene_train-199">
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
    <visual name="wall_004"><origin xyz="0.644795 5.314418 0.25" rpy="0 0 0"/><geometry><box size="1.08959 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="0.644795 5.314418 0.25" rpy="0 0 0"/><geometry><box size="1.08959 0.1 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="6.044795 5.314418 0.25" rpy="0 0 0"/><geometry><box size="7.71041 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="6.044795 5.314418 0.25" rpy="0 0 0"/><geometry><box size="7.71041 0.1 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.097416 4.115894 0.25" rpy="0 0 0"/><geometry><box size="0.950812 0.552102 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.097416 4.115894 0.25" rpy="0 0 0"/><geometry><box size="0.950812 0.552102 0.5"/></geometry></collision>
    <visual name="cylinder_010"><origin xyz="5.277893 1.870841 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.315802" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_010"><origin xyz="5.277893 1.870841 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.315802" length="0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="7.98007 3.036497 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234318" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="7.98007 3.036497 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.234318" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="2.589633 8.600123 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209193" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="2.589633 8.600123 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.209193" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="1.554554 8.061091 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029154" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="1.554554 8.061091 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.029154" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="1.009584 2.88846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025683" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="1.009584 2.88846 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.025683" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="8.142832 7.424681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071646" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="8.142832 7.424681 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.071646" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="5.597142 7.143041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045668" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="5.597142 7.143041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.045668" length="0.5"/></geometry></collision>
  </link>
</robot>
