<?xml version="1.0"?>
<!-- scenebench scene train-011 (rooms-v0, seed 11, hash af3185cf442d771d) -->
<robot name="scene_train-011">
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
    <visual name="wall_004"><origin xyz="4.453998 1.282378 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.364756 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_004"><origin xyz="4.453998 1.282378 0.25" rpy="0 0 0"/><geometry><box size="0.1 2.364756 0.5"/></geometry></collision>
    <visual name="wall_005"><origin xyz="4.453998 4.181847 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.634183 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_005"><origin xyz="4.453998 4.181847 0.25" rpy="0 0 0"/><geometry><box size="0.1 1.634183 0.5"/></geometry></collision>
    <visual name="wall_006"><origin xyz="4.453998 5.150594 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.303311 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_006"><origin xyz="4.453998 5.150594 0.25" rpy="0 0 0"/><geometry><box size="0.1 0.303311 0.5"/></geometry></collision>
    <visual name="wall_007"><origin xyz="4.453998 8.051125 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.697751 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_007"><origin xyz="4.453998 8.051125 0.25" rpy="0 0 0"/><geometry><box size="0.1 3.697751 0.5"/></geometry></collision>
    <visual name="wall_008"><origin xyz="0.425883 4.998938 0.25" rpy="0 0 0"/><geometry><box size="0.651766 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_008"><origin xyz="0.425883 4.998938 0.25" rpy="0 0 0"/><geometry><box size="0.651766 0.1 0.5"/></geometry></collision>
    <visual name="wall_009"><origin xyz="3.052882 4.998938 0.25" rpy="0 0 0"/><geometry><box size="2.802232 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_009"><origin xyz="3.052882 4.998938 0.25" rpy="0 0 0"/><geometry><box size="2.802232 0.1 0.5"/></geometry></collision>
    <visual name="wall_010"><origin xyz="6.47818 4.998938 0.25" rpy="0 0 0"/><geometry><box size="4.048365 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_010"><origin xyz="6.47818 4.998938 0.25" rpy="0 0 0"/><geometry><box size="4.048365 0.1 0.5"/></geometry></collision>
    <visual name="wall_011"><origin xyz="9.651181 4.998938 0.25" rpy="0 0 0"/><geometry><box size="0.497637 0.1 0.5"/></geometry><material name="wall"/></visual>
    <collision name="wall_011"><origin xyz="9.651181 4.998938 0.25" rpy="0 0 0"/><geometry><box size="0.497637 0.1 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="6.595861 2.798026 0.25" rpy="0 0 0"/><geometry><box size="0.521396 0.606834 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="6.595861 2.798026 0.25" rpy="0 0 0"/><geometry><box size="0.521396 0.606834 0.5"/></geometry></collision>
    <visual name="box_013"><origin xyz="3.562094 5.897634 0.25" rpy="0 0 0"/><geometry><box size="0.632238 0.590175 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_013"><origin xyz="3.562094 5.897634 0.25" rpy="0 0 0"/><geometry><box size="0.632238 0.590175 0.5"/></geometry></collision>
    <visual name="box_014"><origin xyz="8.599869 1.361845 0.25" rpy="0 0 0"/><geometry><box size="0.441181 0.781322 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_014"><origin xyz="8.599869 1.361845 0.25" rpy="0 0 0"/><geometry><box size="0.441181 0.781322 0.5"/></geometry></collision>
    <visual name="box_015"><origin xyz="0.914547 8.880254 0.25" rpy="0 0 0"/><geometry><box size="0.580244 0.466287 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_015"><origin xyz="0.914547 8.880254 0.25" rpy="0 0 0"/><geometry><box size="0.580244 0.466287 0.5"/></geometry></collision>
  </link>
</robot>
