<?xml version="1.0"?>
<!-- scenebench scene train-195 (rooms-v0, seed 195, hash 733ab0b89ca234dd) -->
<robot name="scene_train-195">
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
    <visual name="wall_004"><origin xyz="4.315495 0.553813 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.907625 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.315495 0.553813 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.907625 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.315495 5.953813 0.25" rpy="0 0 0"/><geometry><box size="0.1 7.892375 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.315495 5.953813 0.25" rpy="0 0 0"/><geometry><box size="0.1 7.892375 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="6.040496 1.776017 0.25" rpy="0 0 0"/><geometry><box size="0.770219 0.480524 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="6.040496 1.776017 0.25" rpy="0 0 0"/><geometry><box size="0.770219 0.480524 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.802412 6.368033 0.25" rpy="0 0 0"/><geometry><box size="0.399684 0.689284 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.802412 6.368033 0.25" rpy="0 0 0"/><geometry><box size="0.399684 0.689284 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="1.793889 7.299199 0.25" rpy="0 0 0"/><geometry><box size="0.808831 0.683893 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="1.793889 7.299199 0.25" rpy="0 0 0"/><geometry><box size="0.808831 0.683893 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.619513 4.941816 0.25" rpy="0 0 0"/><geometry><box size="0.476904 0.678286 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.619513 4.941816 0.25" rpy="0 0 0"/><geometry><box size="0.476904 0.678286 0.5"/></geometry></collision>
  </link>
</robot>
