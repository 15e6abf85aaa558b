<?xml version="1.0"?>
<!-- scenebench scene test-024 (open-v0, seed 20024, hash b9920628ad79c3e3) -->
<robot name="scene_test-024">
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
    <visual name="box_004"><origin xyz="8.439166 1.54193 0.25" rpy="0 0 1.842018"/><geometry><box size="0.674516 0.438999 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="8.439166 1.54193 0.25" rpy="0 0 1.842018"/><geometry><box size="0.674516 0.438999 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="4.156819 4.991958 0.25" rpy="0 0 2.525068"/><geometry><box size="0.65861 0.803092 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="4.156819 4.991958 0.25" rpy="0 0 2.525068"/><geometry><box size="0.65861 0.803092 0.5"/></geometry></collision>
  </link>
</robot>
