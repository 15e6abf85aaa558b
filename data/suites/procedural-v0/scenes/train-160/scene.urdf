<?xml version="1.0"?>
<!-- scenebench scene train-160 (open-v0, seed 160, hash cd4ce180a13a1afe) -->
<robot name="scene_train-160">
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
    <visual name="box_004"><origin xyz="6.399344 6.30602 0.25" rpy="0 0 1.119076"/><geometry><box size="0.68822 0.712953 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="6.399344 6.30602 0.25" rpy="0 0 1.119076"/><geometry><box size="0.68822 0.712953 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="4.769834 4.629579 0.25" rpy="0 0 0.029539"/><geometry><box size="0.554155 0.546887 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="4.769834 4.629579 0.25" rpy="0 0 0.029539"/><geometry><box size="0.554155 0.546887 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.215014 2.015961 0.25" rpy="0 0 0.375686"/><geometry><box size="0.466924 0.989041 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.215014 2.015961 0.25" rpy="0 0 0.375686"/><geometry><box size="0.466924 0.989041 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="6.512682 3.868969 0.25" rpy="0 0 0.88545"/><geometry><box size="0.305768 0.361375 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="6.512682 3.868969 0.25" rpy="0 0 0.88545"/><geometry><box size="0.305768 0.361375 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="8.17605 4.786123 0.25" rpy="0 0 1.300598"/><geometry><box size="0.786898 0.398952 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="8.17605 4.786123 0.25" rpy="0 0 1.300598"/><geometry><box size="0.786898 0.398952 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="2.450988 3.877248 0.25" rpy="0 0 2.512712"/><geometry><box size="0.377295 0.581498 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="2.450988 3.877248 0.25" rpy="0 0 2.512712"/><geometry><box size="0.377295 0.581498 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.281681 2.025512 0.25" rpy="0 0 0.598971"/><geometry><box size="0.555138 0.560602 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.281681 2.025512 0.25" rpy="0 0 0.598971"/><geometry><box size="0.555138 0.560602 0.5"/></geometry></collision>
  </link>
</robot>
