<?xml version="1.0"?>
<!-- scenebench scene train-102 (cellular-v0, seed 102, hash e04c22ac715bff8a) -->
<robot name="scene_train-102">
  <material name="wall"><color rgba="0.55 0.55 0.6 1"/></material>
  <material name="box"><color rgba="0.8 0.55 0.3 1"/></material>
  <material name="cylinder"><color rgba="0.3 0.55 0.8 1"/></material>
  <material name="post"><color rgba="0.85 0.2 0.2 1"/></material>
  <material name="polygon"><color rgba="0.4 0.7 0.4 1"/></material>
  <link name="obstacles" concave="yes">
    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>
    <visual name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_000"><origin xyz="5 0.05 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_001"><origin xyz="5 9.95 0.25" rpy="0 0 0"/><geometry><box size="10 0.1 0.5"/></geometry></collision>
    <visual name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_002"><origin xyz="0.05 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_003"><origin xyz="9.95 5 0.25" rpy="0 0 0"/><geometry><box size="0.1 9.8 0.5"/></geometry></collision>
    <visual name="box_004"><origin xyz="9.125 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="9.125 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="9.375 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="9.375 9.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="9 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="9 8.375 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="8.875 8.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="8.875 8.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="6 7.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="6 7.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.125 7.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.125 7.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="6.375 7.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="6.375 7.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="2.875 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="2.875 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="2.625 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="2.625 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="2.375 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="2.375 4.875 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="3.125 4.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="3.125 4.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.75 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="3.375 4.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="3.375 4.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="5.75 3.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="5.75 3.875 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.375 3.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.375 3.75 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_018"><origin xyz="4.25 3.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_018"><origin xyz="4.25 3.625 0.25" rpy="0 0 0"/><geometry><box size="0.5 0.25 0.5"/></geometry></collision>
    <visual name="box_019"><origin xyz="5.625 3.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_019"><origin xyz="5.625 3.625 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_020"><origin xyz="8.625 3.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_020"><origin xyz="8.625 3.5 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_021"><origin xyz="4.375 3.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_021"><origin xyz="4.375 3.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_022"><origin xyz="6.625 3.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_022"><origin xyz="6.625 3.25 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.5 0.5"/></geometry></collision>
    <visual name="box_023"><origin xyz="8.875 3.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_023"><origin xyz="8.875 3.375 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_024"><origin xyz="6.375 3.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_024"><origin xyz="6.375 3.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 0.25 0.5"/></geometry></collision>
    <visual name="box_025"><origin xyz="4.625 1.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_025"><origin xyz="4.625 1.125 0.25" rpy="0 0 0"/><geometry><box size="0.25 1.25 0.5"/></geometry></collision>
    <visual name="box_026"><origin xyz="4.375 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_026"><origin xyz="4.375 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry></collision>
    <visual name="box_027"><origin xyz="4.875 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_027"><origin xyz="4.875 1 0.25" rpy="0 0 0"/><geometry><box size="0.25 1 0.5"/></geometry></collision>
  </link>
</robot>
