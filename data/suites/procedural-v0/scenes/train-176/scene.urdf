<?xml version="1.0"?>
<!-- scenebench scene train-176 (open-v0, seed 176, hash 15fdda1b56b8ebd3) -->
<robot name="scene_train-176">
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
    <visual name="box_004"><origin xyz="2.183685 6.920784 0.25" rpy="0 0 0.570838"/><geometry><box size="0.551872 0.87391 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="2.183685 6.920784 0.25" rpy="0 0 0.570838"/><geometry><box size="0.551872 0.87391 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="6.398908 7.19088 0.25" rpy="0 0 0.794992"/><geometry><box size="0.787794 0.324431 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="6.398908 7.19088 0.25" rpy="0 0 0.794992"/><geometry><box size="0.787794 0.324431 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="3.397348 3.201533 0.25" rpy="0 0 1.3778"/><geometry><box size="0.761552 0.778714 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="3.397348 3.201533 0.25" rpy="0 0 1.3778"/><geometry><box size="0.761552 0.778714 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.83254 4.474978 0.25" rpy="0 0 0.309129"/><geometry><box size="0.47343 0.709928 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.83254 4.474978 0.25" rpy="0 0 0.309129"/><geometry><box size="0.47343 0.709928 0.5"/></geometry></collision>
  </link>
</robot>
