<?xml version="1.0"?>
<!-- scenebench scene test-003 (rooms-v0, seed 20003, hash e96cf10e1c1a6d55) -->
<robot name="scene_test-003">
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
    <visual name="wall_004"><origin xyz="4.775896 1.935065 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.670129 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.775896 1.935065 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.670129 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.775896 7.335065 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.129871 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.775896 7.335065 0.25" rpy="0 0 0"/><geometry><box size="0.1 5.129871 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.672327 3.839388 0.25" rpy="0 0 0"/><geometry><box size="0.818719 0.658742 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.672327 3.839388 0.25" rpy="0 0 0"/><geometry><box size="0.818719 0.658742 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="8.426677 2.481131 0.25" rpy="0 0 0"/><geometry><box size="0.684725 0.707527 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="8.426677 2.481131 0.25" rpy="0 0 0"/><geometry><box size="0.684725 0.707527 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.067474 6.531381 0.25" rpy="0 0 0"/><geometry><box size="0.725157 0.580622 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.067474 6.531381 0.25" rpy="0 0 0"/><geometry><box size="0.725157 0.580622 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="6.431095 2.09335 0.25" rpy="0 0 0"/><geometry><box size="0.399432 0.693444 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="6.431095 2.09335 0.25" rpy="0 0 0"/><geometry><box size="0.399432 0.693444 0.5"/></geometry></collision>
  </link>
</robot>
