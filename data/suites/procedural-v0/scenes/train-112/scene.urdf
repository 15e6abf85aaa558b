<?xml version="1.0"?>
<!-- scenebench scene train-112 (open-v0, seed 112, hash d5b293bc6cb8058a) -->
<robot name="scene_train-112">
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
    <visual name="box_004"><origin xyz="3.166352 7.179586 0.25" rpy="0 0 0.822779"/><geometry><box size="0.647519 0.878969 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="3.166352 7.179586 0.25" rpy="0 0 0.822779"/><geometry><box size="0.647519 0.878969 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="7.564549 1.973414 0.25" rpy="0 0 0.709134"/><geometry><box size="0.377728 0.527745 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="7.564549 1.973414 0.25" rpy="0 0 0.709134"/><geometry><box size="0.377728 0.527745 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="4.751864 5.533296 0.25" rpy="0 0 1.547793"/><geometry><box size="0.324743 0.639539 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="4.751864 5.533296 0.25" rpy="0 0 1.547793"/><geometry><box size="0.324743 0.639539 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="7.039801 3.768118 0.25" rpy="0 0 1.685177"/><geometry><box size="0.481046 0.800417 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="7.039801 3.768118 0.25" rpy="0 0 1.685177"/><geometry><box size="0.481046 0.800417 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="7.437659 5.807214 0.25" rpy="0 0 1.607893"/><geometry><box size="0.801643 0.831781 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="7.437659 5.807214 0.25" rpy="0 0 1.607893"/><geometry><box size="0.801643 0.831781 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="3.036579 2.092872 0.25" rpy="0 0 1.383394"/><geometry><box size="0.693341 0.676229 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="3.036579 2.092872 0.25" rpy="0 0 1.383394"/><geometry><box size="0.693341 0.676229 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="4.851693 2.941693 0.25" rpy="0 0 1.814886"/><geometry><box size="0.303488 0.779286 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="4.851693 2.941693 0.25" rpy="0 0 1.814886"/><geometry><box size="0.303488 0.779286 0.5"/></geometry></collision>
  </link>
</robot>
