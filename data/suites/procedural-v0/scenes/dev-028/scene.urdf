<?xml version="1.0"?>
<!-- scenebench scene dev-028 (corridors-v0, seed 10028, hash 5988c5b30054f83c) -->
<robot name="scene_dev-028">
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
    <visual name="box_004"><origin xyz="1.768281 2.186174 0.25" rpy="0 0 0"/><geometry><box size="1.636917 2.386665 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_004"><origin xyz="1.768281 2.186174 0.25" rpy="0 0 0"/><geometry><box size="1.636917 2.386665 0.5"/></geometry></collision>
    <visual name="box_005"><origin xyz="1.768281 5.540922 0.25" rpy="0 0 0"/><geometry><box size="1.636917 2.347952 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_005"><origin xyz="1.768281 5.540922 0.25" rpy="0 0 0"/><geometry><box size="1.636917 2.347952 0.5"/></geometry></collision>
    <visual name="box_006"><origin xyz="1.768281 8.345006 0.25" rpy="0 0 0"/><geometry><box size="1.636917 1.429771 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_006"><origin xyz="1.768281 8.345006 0.25" rpy="0 0 0"/><geometry><box size="1.636917 1.429771 0.5"/></geometry></collision>
    <visual name="box_007"><origin xyz="4.650187 1.731245 0.25" rpy="0 0 0"/><geometry><box size="2.202403 1.621542 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_007"><origin xyz="4.650187 1.731245 0.25" rpy="0 0 0"/><geometry><box size="2.202403 1.621542 0.5"/></geometry></collision>
    <visual name="box_008"><origin xyz="4.650187 4.545492 0.25" rpy="0 0 0"/><geometry><box size="2.202403 2.326781 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_008"><origin xyz="4.650187 4.545492 0.25" rpy="0 0 0"/><geometry><box size="2.202403 2.326781 0.5"/></geometry></collision>
    <visual name="box_009"><origin xyz="4.650187 7.80837 0.25" rpy="0 0 0"/><geometry><box size="2.202403 2.220119 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_009"><origin xyz="4.650187 7.80837 0.25" rpy="0 0 0"/><geometry><box size="2.202403 2.220119 0.5"/></geometry></collision>
    <visual name="box_010"><origin xyz="7.808766 2.581261 0.25" rpy="0 0 0"/><geometry><box size="2.443381 3.102988 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_010"><origin xyz="7.808766 2.581261 0.25" rpy="0 0 0"/><geometry><box size="2.443381 3.102988 0.5"/></geometry></collision>
    <visual name="box_011"><origin xyz="7.808766 5.58322 0.25" rpy="0 0 0"/><geometry><box size="2.443381 1.050558 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_011"><origin xyz="7.808766 5.58322 0.25" rpy="0 0 0"/><geometry><box size="2.443381 1.050558 0.5"/></geometry></collision>
    <visual name="box_012"><origin xyz="7.808766 8.00467 0.25" rpy="0 0 0"/><geometry><box size="2.443381 1.869055 0.5"/></geometry><material name="box"/></visual>
    <collision name="box_012"><origin xyz="7.808766 8.00467 0.25" rpy="0 0 0"/><geometry><box size="2.443381 1.869055 0.5"/></geometry></collision>
  </link>
</robot>
