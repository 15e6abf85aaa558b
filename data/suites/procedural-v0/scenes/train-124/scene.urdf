<?xml version="1.0"?>
<!-- scenebench scene train-124 (corridors-v0, seed 124, hash 10dc9b901da299fa) -->
<robot name="scene_train-124">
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
    <visual name="box_004"><origin xyz="2.633405 2.273126 0.25" rpy="0 0 0"/><geometry><box size="3.152709 2.613881 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.633405 2.273126 0.25" rpy="0 0 0"/><geometry><box size="3.152709 2.613881 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.633405 4.934181 0.25" rpy="0 0 0"/><geometry><box size="3.152709 1.044482 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.633405 4.934181 0.25" rpy="0 0 0"/><geometry><box size="3.152709 1.044482 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.633405 7.751446 0.25" rpy="0 0 0"/><geometry><box size="3.152709 2.594263 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.633405 7.751446 0.25" rpy="0 0 0"/><geometry><box size="3.152709 2.594263 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.754045 1.64417 0.25" rpy="0 0 0"/><geometry><box size="1.174226 1.377955 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.754045 1.64417 0.25" rpy="0 0 0"/><geometry><box size="1.174226 1.377955 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.754045 3.568509 0.25" rpy="0 0 0"/><geometry><box size="1.174226 0.750461 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.754045 3.568509 0.25" rpy="0 0 0"/><geometry><box size="1.174226 0.750461 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.754045 6.943658 0.25" rpy="0 0 0"/><geometry><box size="1.174226 4.253168 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.754045 6.943658 0.25" rpy="0 0 0"/><geometry><box size="1.174226 4.253168 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="8.142687 2.142882 0.25" rpy="0 0 0"/><geometry><box size="1.615403 2.098897 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="8.142687 2.142882 0.25" rpy="0 0 0"/><geometry><box size="1.615403 2.098897 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="8.142687 4.990838 0.25" rpy="0 0 0"/><geometry><box size="1.615403 1.928629 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="8.142687 4.990838 0.25" rpy="0 0 0"/><geometry><box size="1.615403 1.928629 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="8.142687 7.914648 0.25" rpy="0 0 0"/><geometry><box size="1.615403 2.039163 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="8.142687 7.914648 0.25" rpy="0 0 0"/><geometry><box size="1.615403 2.039163 0.5"/></geometry></collision>
  </link>
</robot>
