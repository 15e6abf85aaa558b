<?xml version="1.0"?>
<!-- scenebench scene train-028 (corridors-v0, seed 28, hash 1b0b2212a7cba323) -->
<robot name="scene_train-028">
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
    <visual name="box_004"><origin xyz="2.114741 2.15283 0.25" rpy="0 0 0"/><geometry><box size="2.088748 2.373926 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.114741 2.15283 0.25" rpy="0 0 0"/><geometry><box size="2.088748 2.373926 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="2.114741 4.699179 0.25" rpy="0 0 0"/><geometry><box size="2.088748 0.791538 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="2.114741 4.699179 0.25" rpy="0 0 0"/><geometry><box size="2.088748 0.791538 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="2.114741 7.571876 0.25" rpy="0 0 0"/><geometry><box size="2.088748 3.027159 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="2.114741 7.571876 0.25" rpy="0 0 0"/><geometry><box size="2.088748 3.027159 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="5.031368 1.800442 0.25" rpy="0 0 0"/><geometry><box size="1.79055 1.559649 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="5.031368 1.800442 0.25" rpy="0 0 0"/><geometry><box size="1.79055 1.559649 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="5.031368 5.197043 0.25" rpy="0 0 0"/><geometry><box size="1.79055 3.599319 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="5.031368 5.197043 0.25" rpy="0 0 0"/><geometry><box size="1.79055 3.599319 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="5.031368 8.473981 0.25" rpy="0 0 0"/><geometry><box size="1.79055 1.060629 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="5.031368 8.473981 0.25" rpy="0 0 0"/><geometry><box size="1.79055 1.060629 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.986673 2.130091 0.25" rpy="0 0 0"/><geometry><box size="2.213775 2.086597 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.986673 2.130091 0.25" rpy="0 0 0"/><geometry><box size="2.213775 2.086597 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.986673 4.716242 0.25" rpy="0 0 0"/><geometry><box size="2.213775 1.275385 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.986673 4.716242 0.25" rpy="0 0 0"/><geometry><box size="2.213775 1.275385 0.5"/></geometry></collision>
  </link>
</robot>
