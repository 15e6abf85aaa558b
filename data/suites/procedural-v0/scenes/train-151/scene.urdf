<?xml version="1.0"?>
<!-- scenebench scene train-151 (mixed-v0, seed 151, hash 1c6bcca24c3e395b) -->
<robot name="scene_train-151">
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
    <visual name="wall_004"><origin xyz="4.588816 3.116699 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.033398 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.588816 3.116699 0.25" rpy="0 0 0"/><geometry><box size="0.1 6.033398 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.588816 8.516699 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.766602 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.588816 8.516699 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.766602 0.5"/></geometry></collision>
    <visual name="polygon_006"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_006" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_006.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_007"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_007" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_007.stl" scale="1 1 1"/></geometry></collision>
    <visual name="polygon_008"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry><material name="polygon"/></visual>
    <collision name="polygon_008" concave="yes"><origin xyz="0 0 0" rpy="0 0 0"/><geometry><mesh filename="meshes/obstacle_008.stl" scale="1 1 1"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.251069 8.039171 0.25" rpy="0 0 1.892174"/><geometry><box size="0.572044 0.322815 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.251069 8.039171 0.25" rpy="0 0 1.892174"/><geometry><box size="0.572044 0.322815 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.461041 6.868629 0.25" rpy="0 0 0"/><geometry><box size="0.40307 0.705241 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.461041 6.868629 0.25" rpy="0 0 0"/><geometry><box size="0.40307 0.705241 0.5"/></geometry></collision>
    <visual name="cylinder_011"><origin xyz="0.828431 1.176652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164039" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_011"><origin xyz="0.828431 1.176652 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.164039" length="0.5"/></geometry></collision>
    <visual name="cylinder_012"><origin xyz="3.342178 6.795873 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.383043" length="0.5"/></geometry><material name="cylinder"/></visual>
    <collision name="cylinder_012"><origin xyz="3.342178 6.795873 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.383043" length="0.5"/></geometry></collision>
    <visual name="post_013"><origin xyz="1.730094 6.406399 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064988" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_013"><origin xyz="1.730094 6.406399 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.064988" length="0.5"/></geometry></collision>
    <visual name="post_014"><origin xyz="5.720451 8.715292 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027891" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_014"><origin xyz="5.720451 8.715292 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.027891" length="0.5"/></geometry></collision>
    <visual name="post_015"><origin xyz="7.101567 7.020041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044208" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_015"><origin xyz="7.101567 7.020041 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.044208" length="0.5"/></geometry></collision>
    <visual name="post_016"><origin xyz="8.593569 1.069406 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072481" length="0.5"/></geometry><material name="post"/></visual>
    <collision name="post_016"><origin xyz="8.593569 1.069406 0.25" rpy="0 0 0"/><geometry><cylinder radius="0.072481" length="0.5"/></geometry></collision>
  </link>
</robot>
