<?xml version="1.0"?>
<!-- scenebench scene train-036 (corridors-v0, seed 36, hash 34de546a1070ebbe) -->
<robot name="scene_train-036">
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
    <visual name="box_004"><origin xyz="2.445075 2.631569 0.25" rpy="0 0 0"/><geometry><box size="3.417897 3.73169 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.445075 2.631569 0.25" rpy="0 0 0"/><geometry><box size="3.417897 3.73169 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.445075 5.744568 0.25" rpy="0 0 0"/><geometry><box size="3.417897 1.130909 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.445075 5.744568 0.25" rpy="0 0 0"/><geometry><box size="3.417897 1.130909 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.035512 1.390055 0.25" rpy="0 0 0"/><geometry><box size="2.403682 1.19587 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.035512 1.390055 0.25" rpy="0 0 0"/><geometry><box size="2.403682 1.19587 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.035512 7.691265 0.25" rpy="0 0 0"/><geometry><box size="2.403682 3.057896 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.035512 7.691265 0.25" rpy="0 0 0"/><geometry><box size="2.403682 3.057896 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.617721 2.673195 0.25" rpy="0 0 0"/><geometry><box size="1.203204 3.587026 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.617721 2.673195 0.25" rpy="0 0 0"/><geometry><box size="1.203204 3.587026 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="8.617721 5.529425 0.25" rpy="0 0 0"/><geometry><box size="1.203204 0.554242 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="8.617721 5.529425 0.25" rpy="0 0 0"/><geometry><box size="1.203204 0.554242 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.617721 7.846885 0.25" rpy="0 0 0"/><geometry><box size="1.203204 2.744996 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.617721 7.846885 0.25" rpy="0 0 0"/><geometry><box size="1.203204 2.744996 0.5"/></geometry></collision>
  </link>
</robot>
