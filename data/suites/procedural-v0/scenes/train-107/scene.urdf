<?xml version="1.0"?>
<!-- scenebench scene train-107 (rooms-v0, seed 107, hash c0bdc64121e821b5) -->
<robot name="scene_train-107">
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
    <visual name="wall_004"><origin xyz="5.218348 1.096683 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.993366 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="5.218348 1.096683 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.993366 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="5.218348 3.980284 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.973836 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="5.218348 3.980284 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.973836 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="5.218348 6.401863 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.869321 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="5.218348 6.401863 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.869321 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="5.218348 9.318262 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.163477 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="5.218348 9.318262 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.163477 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="1.137735 4.967202 0.25" rpy="0 0 0"/><geometry><box size="2.07547 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="1.137735 4.967202 0.25" rpy="0 0 0"/><geometry><box size="2.07547 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="4.146909 4.967202 0.25" rpy="0 0 0"/><geometry><box size="2.142877 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="4.146909 4.967202 0.25" rpy="0 0 0"/><geometry><box size="2.142877 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="5.447752 4.967202 0.25" rpy="0 0 0"/><geometry><box size="0.458808 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="5.447752 4.967202 0.25" rpy="0 0 0"/><geometry><box size="0.458808 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="8.238578 4.967202 0.25" rpy="0 0 0"/><geometry><box size="3.322844 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="8.238578 4.967202 0.25" rpy="0 0 0"/><geometry><box size="3.322844 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="1.738627 8.102462 0.25" rpy="0 0 0"/><geometry><box size="0.549362 0.893746 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="1.738627 8.102462 0.25" rpy="0 0 0"/><geometry><box size="0.549362 0.893746 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="2.843834 3.185475 0.25" rpy="0 0 0"/><geometry><box size="0.728005 0.886388 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="2.843834 3.185475 0.25" rpy="0 0 0"/><geometry><box size="0.728005 0.886388 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="7.176612 8.790317 0.25" rpy="0 0 0"/><geometry><box size="0.614682 0.444978 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="7.176612 8.790317 0.25" rpy="0 0 0"/><geometry><box size="0.614682 0.444978 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="2.956817 5.74678 0.25" rpy="0 0 0"/><geometry><box size="0.829693 0.365484 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="2.956817 5.74678 0.25" rpy="0 0 0"/><geometry><box size="0.829693 0.365484 0.5"/></geometry></collision>
  </link>
</robot>
