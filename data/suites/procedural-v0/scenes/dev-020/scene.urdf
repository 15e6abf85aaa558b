<?xml version="1.0"?>
<!-- scenebench scene dev-020 (corridors-v0, seed 10020, hash 7f1532f588cce35b) -->
<robot name="scene_dev-020">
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
    <visual name="box_004"><origin xyz="1.101057 1.547598 0.25" rpy="0 0 0"/><geometry><box size="1.081086 1.883976 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.101057 1.547598 0.25" rpy="0 0 0"/><geometry><box size="1.081086 1.883976 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.101057 3.279106 0.25" rpy="0 0 0"/><geometry><box size="1.081086 0.616869 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.101057 3.279106 0.25" rpy="0 0 0"/><geometry><box size="1.081086 0.616869 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.101057 5.329344 0.25" rpy="0 0 0"/><geometry><box size="1.081086 2.456416 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.101057 5.329344 0.25" rpy="0 0 0"/><geometry><box size="1.081086 2.456416 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="3.478699 1.875881 0.25" rpy="0 0 0"/><geometry><box size="2.579073 2.534004 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="3.478699 1.875881 0.25" rpy="0 0 0"/><geometry><box size="2.579073 2.534004 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="3.478699 4.033786 0.25" rpy="0 0 0"/><geometry><box size="2.579073 0.68591 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="3.478699 4.033786 0.25" rpy="0 0 0"/><geometry><box size="2.579073 0.68591 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.478699 5.606118 0.25" rpy="0 0 0"/><geometry><box size="2.579073 1.515877 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.478699 5.606118 0.25" rpy="0 0 0"/><geometry><box size="2.579073 1.515877 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="3.478699 8.148086 0.25" rpy="0 0 0"/><geometry><box size="2.579073 2.535756 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="3.478699 8.148086 0.25" rpy="0 0 0"/><geometry><box size="2.579073 2.535756 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="6.377884 2.359211 0.25" rpy="0 0 0"/><geometry><box size="2.242037 3.557273 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="6.377884 2.359211 0.25" rpy="0 0 0"/><geometry><box size="2.242037 3.557273 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.377884 5.064667 0.25" rpy="0 0 0"/><geometry><box size="2.242037 0.763614 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.377884 5.064667 0.25" rpy="0 0 0"/><geometry><box size="2.242037 0.763614 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="6.377884 8.924244 0.25" rpy="0 0 0"/><geometry><box size="2.242037 0.884339 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="6.377884 8.924244 0.25" rpy="0 0 0"/><geometry><box size="2.242037 0.884339 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.701563 2.22689 0.25" rpy="0 0 0"/><geometry><box size="1.480419 3.345103 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.701563 2.22689 0.25" rpy="0 0 0"/><geometry><box size="1.480419 3.345103 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="8.701563 5.409478 0.25" rpy="0 0 0"/><geometry><box size="1.480419 2.091968 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="8.701563 5.409478 0.25" rpy="0 0 0"/><geometry><box size="1.480419 2.091968 0.5"/></geometry></collision>
    <visual name="box_016"><origin xyz="8.701563 7.393087 0.25" rpy="0 0 0"/><geometry><box size="1.480419 0.832106 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_016"><origin xyz="8.701563 7.393087 0.25" rpy="0 0 0"/><geometry><box size="1.480419 0.832106 0.5"/></geometry></collision>
    <visual name="box_017"><origin xyz="8.701563 8.832868 0.25" rpy="0 0 0"/><geometry><box size="1.480419 1.136284 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_017"><origin xyz="8.701563 8.832868 0.25" rpy="0 0 0"/><geometry><box size="1.480419 1.136284 0.5"/></geometry></collision>
  </link>
</robot>
